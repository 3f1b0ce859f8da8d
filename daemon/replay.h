// Replaying a recording through the whole pipeline (`fandeck replay`, and
// `fandeck demo` without a touchscreen). Simulated time comes from the
// recording; frames are drawn at fixed simulated instants (fps), so the
// state and every pixel are the same at any --speed, or with --fast.
#pragma once

#include <iosfwd>
#include <string>

#include "daemon/cli_input.h"
#include "daemon/config.h"

namespace fandeck {

struct ReplayOptions {
  InputArgs input;
  Config config = default_config();
  bool headless = false;     // offscreen renderer; no window
  int width = 1920, height = 1080;  // the output's pixels (the fan's screen is turned by config.display.rotation)
  double speed = 1.0;        // wall-clock pacing; ignored with fast
  bool fast = false;         // as fast as the machine goes
  bool until_rest = false;   // go on after the last event until the fan rests
  int fps = 60;              // simulated frame rate of --frames-dir, --trace-states and the window
  std::string screenshot;    // PNG of the last frame
  std::string frames_dir;    // one PNG per frame
  std::size_t first_frame = 0;  // the first frame's number in --frames-dir (frame-NNNNN.png)
  std::string dump_state;    // JSON snapshot at the end
  // One JSON line per frame: {"t_ms": recording time, "fan": what --dump-state
  // writes as "fan"}; the last line is the recording's end (or rest).
  std::string trace_states;
  std::string renderer;      // "gpu", "cpu", "auto"; empty: [display] renderer
  std::string tuio;          // "host:port": every frame out as TUIO 1.1 too
};

struct ReplayResult {
  std::size_t frames = 0;  // frames drawn
};

// Returns an exit code; errors go to `err` as "path:line: reason".
int replay(const ReplayOptions& options, std::ostream& out, std::ostream& err, ReplayResult* result = nullptr);

}  // namespace fandeck
