// The parts of the `libinput record` reader that read the small trees: a
// device description, and numbers with yaml-cpp's conversions.
#pragma once

#include <string>

#include "daemon/input_device.h"
#include "daemon/yaml_tree.h"

namespace fandeck::record_yaml {

inline std::string where(const std::string& path, int line) { return path + ":" + std::to_string(line); }

// A scalar as T: plain decimal quickly, anything else through yaml-cpp's
// conversion (hex, '+'), so what yaml-cpp accepted is still accepted.
// False if it is no T.
template <typename T>
bool to_number(const std::string& s, T& out);

// `node` as T, or InputError "path:line: <what> ..." (`line` where node is missing).
template <typename T>
T number(const std::string& path, const YamlNode* node, int line, const char* what);

// A device whose evdev description has an X axis.
bool is_touch(const YamlNode* evdev);

// The evdev map of a device entry (`device_line`: where the entry starts).
DeviceInfo read_device(const std::string& path, const YamlNode* evdev, int device_line);

}  // namespace fandeck::record_yaml
