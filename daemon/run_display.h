// Display: the run loop's part that owns the screens: one renderer (a
// window, full screen on the table's output) per table, SDL's event queue
// (window sizes, development keys and mouse, lost displays) and every
// decision to draw and present. A screen is drawn when something changed
// (invalidate(), touched()) or while its fan moves, at most once per
// refresh; at rest nothing is drawn and SDL is only pumped four times a
// second.
//
// Touch comes from one source only (Sources): SDL's own touch and
// mouse-from-touch events are switched off and its finger events ignored
// (on KMSDRM SDL opens the input devices itself).
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "daemon/config.h"
#include "daemon/present_latency.h"
#include "renderer/renderer.h"

union SDL_Event;

namespace fandeck {

class Metrics;
class Schedule;
class Tables;

// The renderer's options for [display] (target, size, vsync, renderer),
// with SDL's hints set: SDL turns no touch into a mouse or back, and
// [display] driver picks SDL's video driver unless SDL_VIDEODRIVER does.
// The one owner of that mapping (`fandeck run`, `fandeck calibrate`).
RendererOptions renderer_options(const DisplaySettings& display, bool window);

class Display {
 public:
  // One screen per table of `config` (full screen on its [[table]] output,
  // or a window). nullptr (with the reason logged) when a screen cannot be
  // opened or an output is not there. `display` is [display] with the
  // command line's overrides.
  static std::unique_ptr<Display> open(const DisplaySettings& display, const Config& config, bool window,
                                       std::ostream& log);
  ~Display();

  std::size_t size() const { return screens_.size(); }
  int width(std::size_t i = 0) const { return screens_[i].renderer->width(); }
  int height(std::size_t i = 0) const { return screens_[i].renderer->height(); }
  const std::string& output(std::size_t i) const { return screens_[i].output; }

  void invalidate();  // something changed: draw every screen next round
  // Input for table i stamped t_us (kernel, CLOCK_MONOTONIC) arrived: its
  // next frame presented reflects it; latency counts from the oldest stamp.
  void touched(std::size_t i, std::int64_t t_us);
  const PresentLatency& latency() const { return latency_; }
  std::uint64_t frames_presented() const;  // every screen's
  std::uint64_t frames_presented(std::size_t i) const { return screens_[i].renderer->frames_presented(); }
  // The next frame while anything moves, else the next SDL pump.
  void watch(Schedule& schedule, const Tables& tables) const;
  // SDL's queue: window size, keys, the development mouse. False on quit.
  bool pump(Tables& tables);
  // Draws and presents each screen whose table changed or moves, as the
  // tables are: the loop brings them to its time before (never later than
  // the time it read before draining the touchscreens).
  void frame(Tables& tables);
  // Frames, frame times and input-to-present latency counted into `metrics`.
  void report_to(Metrics& metrics) { metrics_ = &metrics; }
  // A snapshot with nothing in sight: the backdrop alone (blank, calibrate).
  static FanSnapshot nothing();
  // Draws table i now and saves its screen as PNG.
  bool screenshot(Tables& tables, std::size_t i, const std::string& path, std::string* why);
  // Why a display is gone (a failed present, SDL's render device reset or
  // a table's display disconnected), "" while they are there. The loop
  // then ends with exit 1, so systemd restarts us on fresh displays.
  const std::string& lost() const { return lost_; }

 private:
  struct Screen {
    std::unique_ptr<Renderer> renderer;
    std::string output;  // what [[table]] output named ("" by default)
    int display = 0;     // SDL's display index
    bool dirty = true;
    bool black = false;  // a blanked screen shows its black frame: draw nothing
    bool mouse_down = false;
    std::int64_t last_draw_us = 0;
    std::int64_t oldest_input_us = 0;  // the oldest touch not yet presented; 0: none
    double fps = 60;                   // smoothed, for the overlay
  };
  Display(std::vector<Screen> screens, Style upright, bool overlay);
  static bool open_screens(const DisplaySettings& d, const Config& config, bool window, std::vector<Screen>& out,
                           std::ostream& log);
  std::size_t screen_of(std::uint32_t window_id) const;  // 0 when none matches
  void window_event(const SDL_Event& ev, Tables& tables);
  bool key(const SDL_Event& ev, Tables& tables);  // false: quit
  void mouse(const SDL_Event& ev, Tables& tables);
  void frame(std::size_t i, Tables& tables);
  void draw(std::size_t i, Tables& tables);
  void draw_black(Screen& s);

  std::vector<Screen> screens_;
  Style upright_;  // the look for an upright screen; turned per table rotation
  bool overlay_on_;
  int reorient_next_ = 0;  // the `r` key steps through the blades
  PresentLatency latency_;
  Metrics* metrics_ = nullptr;
  std::string lost_;
};

}  // namespace fandeck
