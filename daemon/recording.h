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
  int parse_passes = 0;                // times a parser went over the text (damage included): 1 per file
};

// Reads either format (detected from the content). `desc_path` names the
// evemu .desc file of a split recording; then `path` holds only E: lines.
Recording read_recording(const std::string& path, const std::string& desc_path = {});

Recording read_evemu(const std::string& path, const std::string& desc_path = {});
Recording read_libinput_record(const std::string& path);

// The highest code an event of `type` can carry (libevdev's table), or -1
// for a type without a defined range. Readers refuse codes above it: an
// EV_ABS code past ABS_MAX would index libmtdev's 64-entry axis table.
int max_event_code(int type);
// "" if (type, code) can come from a device, else the reason.
std::string event_code_problem(int type, int code);

// Writes `rec` as a `libinput record` (version 1) YAML document, one
// `- evdev:` block per SYN_REPORT frame, as libinput record does.
void write_libinput_record(const Recording& rec, std::ostream& out);

}  // namespace fandeck
