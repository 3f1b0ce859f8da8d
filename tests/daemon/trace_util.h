// Shared by the input-stage tests: decoding a file and running commands.
#pragma once

#include <string>
#include <vector>

#include "daemon/mt_decoder.h"
#include "daemon/recording.h"

namespace fandeck::test {

inline std::string trace(const std::string& name) { return std::string(FANDECK_TRACES) + "/" + name; }

inline std::vector<TouchFrame> decode_file(const std::string& path, const std::string& desc = {}) {
  Recording rec = read_recording(path, desc);
  return decode_all(rec.device, rec.events);
}

struct Run {
  int status = -1;
  std::string out;  // stdout and stderr, in that order
  std::string err;
};

// Runs a shell command, capturing stdout and stderr separately.
Run run(const std::string& command);

// Active slots after each frame, as the peer prints them.
std::vector<std::pair<std::int64_t, std::vector<bool>>> slot_states(const std::vector<TouchFrame>& frames,
                                                                     int slots);

}  // namespace fandeck::test
