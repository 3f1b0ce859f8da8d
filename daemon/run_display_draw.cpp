// Display's drawing and presenting: per screen, only when its table changed
// or moves, and never while it is blanked.
#include <SDL.h>

#include "daemon/metrics.h"
#include "daemon/rotation.h"
#include "daemon/run_display.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

constexpr std::int64_t pump_us = 250'000;          // idle wake-ups to keep the windows responsive
constexpr std::int64_t frame_us = 1'000'000 / 60;  // pacing where no vsync does it (offscreen)

}  // namespace

void Display::watch(Schedule& schedule, const Tables& tables) const {
  schedule.wake_by(schedule.now() + pump_us);
  for (std::size_t i = 0; i < screens_.size() && i < tables.size(); ++i) {
    const Screen& s = screens_[i];
    if (tables.mode(i) != Mode::blank && (s.dirty || !tables.at_rest(i))) schedule.wake_by(s.last_draw_us + frame_us);
  }
}

void Display::frame(Tables& tables) {
  for (std::size_t i = 0; i < screens_.size() && i < tables.size() && lost_.empty(); ++i) frame(i, tables);
}

void Display::frame(std::size_t i, Tables& tables) {
  Screen& s = screens_[i];
  if (tables.mode(i) == Mode::blank) {
    if (!s.black) draw_black(s);  // once; then no drawing and no presenting at all
    return;
  }
  if (s.black) s.dirty = true;  // woken
  s.black = false;
  if (!s.dirty && tables.at_rest(i)) return;
  // The tables as the loop left them, at the time it read before draining
  // the touchscreens. Stepping them on to a clock read now would pass the
  // stamps of frames that came in since: read next round, they could only
  // be applied late (the live fan then ended apart from a replay's).
  const std::int64_t start = monotonic_us();
  draw(i, tables);
  if (!s.renderer->present()) {  // waits for vsync on a real display
    lost_ = std::string("presenting a frame failed: ") + SDL_GetError();
    if (metrics_) metrics_->error("present");
    return;
  }
  s.last_draw_us = monotonic_us();
  const std::int64_t input_us = s.oldest_input_us;
  s.oldest_input_us = 0;
  s.dirty = false;
  if (input_us) latency_.record(static_cast<double>(s.last_draw_us - input_us) / 1000.0);
  if (!metrics_) return;
  metrics_->frame_presented(static_cast<double>(s.last_draw_us - start) / 1e6);
  if (input_us) metrics_->input_to_present(static_cast<double>(s.last_draw_us - input_us) / 1e6);
}

void Display::draw(std::size_t i, Tables& tables) {
  Screen& s = screens_[i];
  Renderer& r = *s.renderer;
  const Table& table = tables.table(i);
  const Rotation rot = table.options().rotation;
  const int w = r.width(), h = r.height();
  const FanSnapshot fan = on_output(table.snapshot(), rot, w, h);
  r.style() = on_output(upright_, rot);
  if (!overlay_on_) return r.draw(fan);
  Overlay ov = on_output(table.overlay(), rot, w, h);
  const std::int64_t t = monotonic_us();
  if (s.last_draw_us > 0 && t > s.last_draw_us) s.fps = 0.9 * s.fps + 0.1 * (1e6 / static_cast<double>(t - s.last_draw_us));
  ov.fps = s.fps;
  ov.latency_ms = latency_.p50(), ov.latency_p99_ms = latency_.p99();
  r.draw(fan, &ov);
}

void Display::draw_black(Screen& s) {
  // Nothing but a black backdrop.
  Style black = upright_;
  black.background_top = black.background_bottom = Colour{0, 0, 0};
  black.vignette = 0;
  black.shadow_alpha = 0;
  s.renderer->style() = black;
  s.renderer->draw(nothing());
  s.renderer->present();
  s.black = true;
  s.dirty = false;
}

bool Display::screenshot(Tables& tables, std::size_t i, const std::string& path, std::string* why) {
  if (i >= screens_.size() || i >= tables.size()) {
    if (why) *why = "no table " + std::to_string(i);
    return false;
  }
  Renderer& r = *screens_[i].renderer;
  const Table& table = tables.table(i);
  r.style() = on_output(upright_, table.options().rotation);
  r.draw(on_output(table.snapshot(), table.options().rotation, r.width(), r.height()));
  return r.save_png(path, why);
}

}  // namespace fandeck
