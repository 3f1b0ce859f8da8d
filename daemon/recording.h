// Recorded evdev traces: `libinput record` YAML and `evemu-record` text
// (evemu 1.0-1.3, and the old split .desc + .events pair).
//
// Errors in the device description throw InputError ("path:line: reason").
// An error among the events keeps every event before it and sets `damage`:
// a truncated recording still decodes up to where it broke.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "daemon/input_device.h"

namespace fandeck {

enum class RecordingFormat { evemu, libinput_record };

struct Recording {
  std::string path;
  RecordingFormat format = RecordingFormat::evemu;
  DeviceInfo device;
  std::vector<RawEvent> events;       // times relative to the first event
  std::optional<std::string> damage;  // "path:line: reason" where reading stopped
};

// Reads either format (detected from the content). `desc_path` names the
// evemu .desc file of a split recording; then `path` holds only E: lines.
Recording read_recording(const std::string& path, const std::string& desc_path = {});

Recording read_evemu(const std::string& path, const std::string& desc_path = {});
Recording read_libinput_record(const std::string& path);

// Writes `rec` as a `libinput record` (version 1) YAML document, one
// `- evdev:` block per SYN_REPORT frame, as libinput record does.
void write_libinput_record(const Recording& rec, std::ostream& out);

}  // namespace fandeck
