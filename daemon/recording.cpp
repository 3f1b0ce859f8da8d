#include "daemon/recording.h"

#include <libevdev/libevdev.h>
#include <linux/input.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>

namespace fandeck {

namespace {

// A libinput recording is YAML whose first content says so; anything else
// is read as evemu, whose parser reports what it does not understand.
bool looks_like_libinput_record(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::string line;
  for (int n = 0; n < 20 && std::getline(in, line); ++n) {
    if (line.rfind("# libinput record", 0) == 0) return true;
    if (line.rfind("version:", 0) == 0 || line.rfind("ndevices:", 0) == 0 ||
        line.rfind("devices:", 0) == 0)
      return true;
    if (line.rfind("# EVEMU", 0) == 0 || line.rfind("N:", 0) == 0 ||
        line.rfind("E:", 0) == 0)
      return false;
  }
  return false;
}

}  // namespace

// Hours of touch data fit in far less; a bigger file is not a recording
// worth parsing into memory (yaml-cpp holds the whole document).
constexpr std::uintmax_t max_recording_bytes = 64u << 20;

int max_event_code(int type) { return libevdev_event_type_get_max(static_cast<unsigned>(type)); }

std::string event_code_problem(int type, int code) {
  if (type < 0 || type > EV_MAX) return "event type " + std::to_string(type) + " out of range";
  const int max = max_event_code(type);
  if (code >= 0 && code <= (max >= 0 ? max : KEY_MAX)) return {};
  char hex[16];
  std::snprintf(hex, sizeof hex, "%#x", static_cast<unsigned>(code));
  return std::string("event code ") + hex + " out of range for event type " + std::to_string(type);
}

Recording read_recording(const std::string& path, const std::string& desc_path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_recording_bytes)
    throw InputError(path, "too large for a recording (" + std::to_string(size >> 20) + " MiB; at most " +
                               std::to_string(max_recording_bytes >> 20) + " MiB)");
  try {
    if (desc_path.empty() && looks_like_libinput_record(path)) return read_libinput_record(path);
    return read_evemu(path, desc_path);
  } catch (const std::bad_alloc&) {  // within the cap, but not within this process' memory
    throw InputError(path, "out of memory reading the recording (more than this process may use)");
  }
}

}  // namespace fandeck
