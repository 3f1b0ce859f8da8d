#include "daemon/run_display.h"

#include <SDL.h>

#include <algorithm>
#include <ostream>

#include "daemon/metrics.h"
#include "daemon/rotation.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

constexpr std::int64_t pump_us = 250'000;       // idle wake-ups to keep the window responsive
constexpr std::int64_t frame_us = 1'000'000 / 60;  // pacing where no vsync does it (offscreen)
constexpr std::int32_t mouse_finger = 1 << 30;     // the development mouse's contact id

}  // namespace

std::unique_ptr<Display> Display::open(const DisplaySettings& d, bool window, std::ostream& log) {
  // One touch source: ours. SDL must not turn touches into mouse events (or
  // the reverse); the signal pipe already handles SIGINT and SIGTERM.
  SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
  SDL_SetHint(SDL_HINT_MOUSE_TOUCH_EVENTS, "0");
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  if (!d.driver.empty() && !SDL_getenv("SDL_VIDEODRIVER")) SDL_setenv("SDL_VIDEODRIVER", d.driver.c_str(), 1);
  RendererOptions ropt;
  ropt.target = d.fullscreen && !window ? Target::fullscreen : Target::window;
  ropt.width = d.width;
  ropt.height = d.height;
  ropt.vsync = d.vsync;
  parse_backend(d.renderer, ropt.backend);
  std::string why;
  auto renderer = Renderer::create(ropt, &why);
  if (!renderer) {
    log << "fandeck: cannot open the display: " << why << '\n';
    return nullptr;
  }
  log << "fandeck: " << describe_backend(*renderer) << '\n';
  return std::unique_ptr<Display>(new Display(std::move(renderer), d.debug_overlay));
}

Display::Display(std::unique_ptr<Renderer> renderer, bool overlay)
    : renderer_(std::move(renderer)), upright_(renderer_->style()), overlay_on_(overlay) {}

void Display::touched(std::int64_t t_us) {
  if (!oldest_input_us_) oldest_input_us_ = t_us;
  dirty_ = true;
}

void Display::watch(Schedule& schedule, const Tables& tables) const {
  const bool busy = tables.mode() != Mode::blank && (dirty_ || !tables.at_rest());
  schedule.wake_by(busy ? last_draw_us_ + frame_us : schedule.now() + pump_us);
}

bool Display::pump(Tables& tables) {
  SDL_Event ev;
  bool running = true;
  while (SDL_PollEvent(&ev)) {
    switch (ev.type) {
      case SDL_QUIT: running = false; break;
      case SDL_WINDOWEVENT:
        if (ev.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && renderer_->update_output_size())
          tables.resize(renderer_->width(), renderer_->height());
        dirty_ = true;
        break;
      case SDL_RENDER_DEVICE_RESET:
        lost_ = "the render device was reset";
        running = false;
        break;
      case SDL_DISPLAYEVENT:
        if (ev.display.event == SDL_DISPLAYEVENT_DISCONNECTED && ev.display.display == 0) {
          lost_ = "the display was disconnected";
          running = false;
        }
        break;
      case SDL_KEYDOWN:
        if (!key(ev.key.keysym.sym, tables)) running = false;
        break;
      case SDL_MOUSEBUTTONDOWN:
      case SDL_MOUSEBUTTONUP:
      case SDL_MOUSEMOTION: mouse(ev, tables); break;
      default: break;  // SDL_FINGER*: the real touch input comes from Sources
    }
  }
  return running;
}

bool Display::key(int sym, Tables& tables) {
  Table& table = tables.table();
  Fan& fan = table.fan();
  switch (sym) {
    case SDLK_l: fan.set_lock(!fan.locked(), table.fan_now_us()); break;
    case SDLK_g: fan.set_grid(!fan.grid(), table.fan_now_us()); break;
    case SDLK_r:
      if (const int n = fan.blade_count()) fan.reorient(reorient_next_++ % n, table.fan_now_us());
      break;
    case SDLK_o: overlay_on_ = !overlay_on_; break;
    case SDLK_ESCAPE:
      if (renderer_->target() == Target::window) return false;
      break;
    default: break;
  }
  table.poke();
  dirty_ = true;
  return true;
}

void Display::mouse(const SDL_Event& ev, Tables& tables) {
  // Development only: the mouse is one finger in a window. Events SDL
  // synthesised from touches (which=SDL_TOUCH_MOUSEID) never count.
  if (renderer_->target() != Target::window || ev.button.which == SDL_TOUCH_MOUSEID) return;
  if (ev.type == SDL_MOUSEMOTION && !mouse_down_) return;
  const bool up = ev.type == SDL_MOUSEBUTTONUP;
  const int mx = ev.type == SDL_MOUSEMOTION ? ev.motion.x : ev.button.x;
  const int my = ev.type == SDL_MOUSEMOTION ? ev.motion.y : ev.button.y;
  Contact c;
  c.id = mouse_finger;
  c.state = ev.type == SDL_MOUSEBUTTONDOWN ? ContactState::down : up ? ContactState::up : ContactState::move;
  c.nx = std::clamp(mx * renderer_->pixel_density() / renderer_->width(), 0.0f, 1.0f);
  c.ny = std::clamp(my * renderer_->pixel_density() / renderer_->height(), 0.0f, 1.0f);
  c.x_mm = c.nx * 520;  // a mouse has no size: pretend a 24" screen
  c.y_mm = c.ny * 290;
  mouse_down_ = !up;
  tables.feed(TouchFrame{monotonic_us(), {c}});
  dirty_ = true;
}

void Display::frame(Tables& tables) {
  if (tables.mode() == Mode::blank) {
    if (!black_) draw_black();  // once; then no drawing and no presenting at all
    return;
  }
  if (black_) dirty_ = true;  // woken
  black_ = false;
  if (!dirty_ && tables.at_rest()) return;
  const std::int64_t start = monotonic_us();
  tables.advance_to(start);
  draw(tables);
  if (!lost_.empty()) return;
  if (!renderer_->present()) {  // waits for vsync on a real display
    lost_ = std::string("presenting a frame failed: ") + SDL_GetError();
    if (metrics_) metrics_->error("present");
    return;
  }
  last_draw_us_ = monotonic_us();
  const std::int64_t input_us = oldest_input_us_;
  oldest_input_us_ = 0;
  dirty_ = false;
  if (input_us) latency_.record(static_cast<double>(last_draw_us_ - input_us) / 1000.0);
  if (!metrics_) return;
  metrics_->frame_presented(static_cast<double>(last_draw_us_ - start) / 1e6);
  if (input_us) metrics_->input_to_present(static_cast<double>(last_draw_us_ - input_us) / 1e6);
}

void Display::draw(Tables& tables) {
  const Table& table = tables.table();
  const Rotation r = table.options().rotation;
  const int w = renderer_->width(), h = renderer_->height();
  const FanSnapshot fan = on_output(table.snapshot(), r, w, h);
  renderer_->style() = on_output(upright_, r);
  if (!overlay_on_) return renderer_->draw(fan);
  Overlay ov = on_output(table.overlay(), r, w, h);
  const std::int64_t t = monotonic_us();
  if (last_draw_us_ > 0 && t > last_draw_us_) fps_ = 0.9 * fps_ + 0.1 * (1e6 / static_cast<double>(t - last_draw_us_));
  ov.fps = fps_;
  ov.latency_ms = latency_.p50(), ov.latency_p99_ms = latency_.p99();
  renderer_->draw(fan, &ov);
}

FanSnapshot Display::nothing() {
  FanSnapshot s;  // no blade, and the cover far off any canvas
  s.cover.attached = false;
  s.cover.pivot = {-1e5f, -1e5f};
  s.cover.tip = {-1e5f + 1, -1e5f};
  s.cover.width_px = 1;
  return s;
}

void Display::draw_black() {
  // Nothing but a black backdrop.
  Style black = upright_;
  black.background_top = black.background_bottom = Colour{0, 0, 0};
  black.vignette = 0;
  black.shadow_alpha = 0;
  renderer_->style() = black;
  renderer_->draw(nothing());
  renderer_->present();
  black_ = true;
  dirty_ = false;
}

bool Display::screenshot(Tables& tables, const std::string& path, std::string* why) {
  const Table& table = tables.table();
  renderer_->style() = on_output(upright_, table.options().rotation);
  renderer_->draw(on_output(table.snapshot(), table.options().rotation, renderer_->width(), renderer_->height()));
  return renderer_->save_png(path, why);
}

}  // namespace fandeck
