// What every subcommand that reads a recording shares: its arguments, and
// turning them into a recording plus decoder options.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "daemon/mt_decoder.h"
#include "daemon/recording.h"

namespace fandeck {

struct InputArgs {
  std::string path, desc, surface;
};

void add_input_args(CLI::App* cmd, InputArgs& a);

// "WxH" with positive numbers (millimetres or pixels).
bool parse_size(const std::string& s, double& w, double& h);

// The exit code once a command has used `rec`: 0, or 2 when it was damaged
// (after saying where, and that `kept` was done with what came before).
int finish(const Recording& rec, const char* kept);

// Writes `rec` as `libinput record` YAML to `out_path` ("-": standard
// output). False, after saying so on stderr, when the file cannot be written.
bool write_recording_file(const Recording& rec, const std::string& out_path);

// Reads the recording; throws InputError (also for a bad --surface-mm).
Recording open_recording(const InputArgs& a, DecoderOptions& options);

}  // namespace fandeck
