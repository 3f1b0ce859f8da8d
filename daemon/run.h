// `fandeck run`: the kiosk's main loop.
//
// One poll() over the touch source, the signal pipe and the control socket;
// SDL's events are pumped on each wake-up. While anything moves it steps
// the fan to the monotonic clock and presents each frame with vsync; at rest
// with nobody touching it sleeps in poll() (SDL is pumped four times a
// second), so idle CPU is near zero. Touch comes from one source only: SDL's
// own touch and mouse-from-touch events are switched off and its finger
// events ignored (on KMSDRM SDL opens the input devices itself).
#pragma once

#include <iosfwd>
#include <string>

namespace fandeck {

struct RunOptions {
  std::string config_path;   // empty: the installed path if it exists, else built-in defaults
  std::string control_path;  // overrides the configured socket
  bool window = false;       // a development window even if the config says full screen
  int exit_after_ms = -1;    // stop by itself (tests, benchmarks); -1: run until SIGTERM
  std::string renderer;      // "gpu", "cpu", "auto"; empty: [display] renderer
};

int run(const RunOptions& options, std::ostream& log);

}  // namespace fandeck
