// The fandeck subcommands. Each registers itself on the CLI11 app; exit
// codes: 0 fine, 2 bad input (a malformed recording or config), 1 anything else.
#pragma once

#include <CLI/CLI.hpp>

namespace fandeck {

enum ExitCode { exit_ok = 0, exit_failure = 1, exit_bad_input = 2 };

// Sets `*result` when the subcommand ran.
void add_input_commands(CLI::App& app, int* result);    // frames, convert, devices, record
void add_record_command(CLI::App& app, int* result);    // record
void add_gesture_commands(CLI::App& app, int* result);  // gestures
void add_kiosk_commands(CLI::App& app, int* result);    // config check, ctl
void add_pipeline_commands(CLI::App& app, int* result); // run, replay, demo

}  // namespace fandeck
