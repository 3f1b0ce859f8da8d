// Display: the run loop's part that owns the screen: the renderer, SDL's
// event queue (window size, development keys and mouse) and every decision
// to draw and present. A frame is drawn when something changed
// (invalidate(), touched()) or while the fan moves, at most once per
// refresh; at rest nothing is drawn and SDL is only pumped four times a
// second.
//
// Touch comes from one source only (Sources): SDL's own touch and
// mouse-from-touch events are switched off and its finger events ignored
// (on KMSDRM SDL opens the input devices itself).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "daemon/config.h"
#include "daemon/present_latency.h"
#include "renderer/renderer.h"

union SDL_Event;

namespace fandeck {

class Metrics;
class Schedule;
class Tables;

class Display {
 public:
  // nullptr (with the reason logged) when the display cannot be opened.
  // `window`: a development window even if the configuration says full screen.
  static std::unique_ptr<Display> open(const DisplaySettings& settings, bool window, std::ostream& log);

  int width() const { return renderer_->width(); }
  int height() const { return renderer_->height(); }

  void invalidate() { dirty_ = true; }  // something changed: draw next round
  // Input stamped t_us (kernel, CLOCK_MONOTONIC) arrived: the next frame
  // presented reflects it; its latency counts from the oldest such stamp.
  void touched(std::int64_t t_us);
  const PresentLatency& latency() const { return latency_; }
  std::uint64_t frames_presented() const { return renderer_->frames_presented(); }
  // The next frame while anything moves, else the next SDL pump.
  void watch(Schedule& schedule, const Tables& tables) const;
  // SDL's queue: window size, keys, the development mouse. False on quit.
  bool pump(Tables& tables);
  // Draws and presents if something changed or the fan moves.
  void frame(Tables& tables);
  // Frames, frame times and input-to-present latency counted into `metrics`.
  void report_to(Metrics& metrics) { metrics_ = &metrics; }
  // A snapshot with nothing in sight: the backdrop alone (blank, calibrate).
  static FanSnapshot nothing();
  // Draws the tables now and saves the canvas as PNG.
  bool screenshot(Tables& tables, const std::string& path, std::string* why);
  // Why the display is gone (a failed present, SDL's render device reset
  // or display disconnected), "" while it is there. The loop then ends
  // with exit 1, so systemd restarts us on a fresh display.
  const std::string& lost() const { return lost_; }

 private:
  Display(std::unique_ptr<Renderer> renderer, bool overlay);
  bool key(int sym, Tables& tables);  // false: quit
  void mouse(const SDL_Event& ev, Tables& tables);
  void draw(Tables& tables);
  void draw_black();

  std::unique_ptr<Renderer> renderer_;
  Style upright_;  // the look for an upright screen; turned per table rotation
  bool overlay_on_;
  bool dirty_ = true;
  bool black_ = false;  // a blanked screen shows its black frame: draw nothing
  bool mouse_down_ = false;
  int reorient_next_ = 0;  // the `r` key steps through the blades
  std::int64_t last_draw_us_ = 0;
  std::int64_t oldest_input_us_ = 0;  // the oldest touch not yet presented; 0: none
  PresentLatency latency_;
  Metrics* metrics_ = nullptr;
  double fps_ = 60;  // smoothed, for the overlay
  std::string lost_;
};

}  // namespace fandeck
