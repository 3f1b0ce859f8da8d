#include "daemon/recording.h"

#include <filesystem>
#include <fstream>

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

Recording read_recording(const std::string& path, const std::string& desc_path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_recording_bytes)
    throw InputError(path, "too large for a recording (" + std::to_string(size >> 20) + " MiB; at most " +
                               std::to_string(max_recording_bytes >> 20) + " MiB)");
  if (desc_path.empty() && looks_like_libinput_record(path))
    return read_libinput_record(path);
  return read_evemu(path, desc_path);
}

}  // namespace fandeck
