// `fandeck run`: the kiosk's main loop, in parts with one concern each,
// around one poll():
//
//   Schedule (run_schedule.h)  the poll() and its timers: each part says what
//                              it waits for and by when it must run again
//   Sources  (run_sources.h)   the touchscreens: open, retry, read, feed
//                              each to its own table
//   Tables   (run_tables.h)    the tables (one per [[table]] screen) and the
//                              running configuration; reloads land in
//                              Tables::apply
//   Display  (run_display.h)   the screens (one renderer per table): SDL's
//                              events and every draw and present decision
//   Control  (run_control.h)   the operator: control socket, signals, systemd
//
// While anything moves it steps the fan to the monotonic clock and presents
// each frame with vsync; at rest with nobody touching it sleeps in poll()
// (SDL is pumped four times a second), so idle CPU is near zero.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace fandeck {

struct RunOptions {
  std::string config_path;   // empty: the installed path if it exists, else built-in defaults
  std::string control_path;  // overrides the configured socket
  bool window = false;       // a development window even if the config says full screen
  int exit_after_ms = -1;    // stop by itself (tests, benchmarks); -1: run until SIGTERM
  std::string renderer;      // "gpu", "cpu", "auto"; empty: [display] renderer
  int rotation = -1;         // overrides [display] rotation (also across reloads); -1: the file's
  // Recordings played as touchscreens instead of the live ones, each into
  // the table its device's name maps to (tests, trying out [[table]]).
  std::vector<std::string> touch_recordings;
};

int run(const RunOptions& options, std::ostream& log);

}  // namespace fandeck
