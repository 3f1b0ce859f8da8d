#include "daemon/run_display.h"

#include <SDL.h>

#include <algorithm>
#include <ostream>

#include "daemon/outputs.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

constexpr std::int32_t mouse_finger = 1 << 30;  // the development mouse's contact id

}  // namespace

RendererOptions renderer_options(const DisplaySettings& d, bool window) {
  // One touch source: ours. SDL must not turn touches into mouse events (or the reverse).
  SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
  SDL_SetHint(SDL_HINT_MOUSE_TOUCH_EVENTS, "0");
  if (!d.driver.empty() && !SDL_getenv("SDL_VIDEODRIVER")) SDL_setenv("SDL_VIDEODRIVER", d.driver.c_str(), 1);
  RendererOptions o;
  o.target = d.fullscreen && !window ? Target::fullscreen : Target::window;
  o.width = d.width;
  o.height = d.height;
  o.vsync = d.vsync;
  parse_backend(d.renderer, o.backend);
  return o;
}

bool Display::open_screens(const DisplaySettings& d, const Config& config, bool window, std::vector<Screen>& out,
                           std::ostream& log) {
  const RendererOptions base = renderer_options(d, window);
  const bool full = base.target == Target::fullscreen;
  const std::vector<Output> outputs = list_outputs();
  if (!config.tables.empty()) log << "fandeck: outputs: " << (outputs.empty() ? "none" : describe(outputs)) << '\n';
  for (std::size_t i = 0; i < table_count(config); ++i) {
    Screen s;
    RendererOptions o = base;
    if (i < config.tables.size()) {
      const TableSettings& t = config.tables[i];
      s.output = t.output.empty() ? std::to_string(t.output_index) : t.output;
      std::string why;
      s.display = find_output(t, outputs, &why);
      if (s.display < 0 && full) {  // a window shows anywhere (development, tests)
        log << "fandeck: table " << i << ": " << why << '\n';
        return false;
      }
      o.display = std::max(0, s.display);
      o.title = "fandeck: table " + std::to_string(i) + " (" + s.output + ")";
    }
    for (const Screen& other : out)
      if (full && other.display == s.display) {
        log << "fandeck: table " << i << ": display " << s.display << " already shows table " << (&other - out.data()) << '\n';
        return false;
      }
    std::string why;
    s.renderer = Renderer::create(o, &why);
    if (!s.renderer) {
      log << "fandeck: cannot open the display" << (out.empty() ? "" : " of table " + std::to_string(i)) << ": " << why << '\n';
      return false;
    }
    log << "fandeck: " << (config.tables.size() > 1 ? "table " + std::to_string(i) + ": " : "") << describe_backend(*s.renderer)
        << '\n';
    out.push_back(std::move(s));
  }
  return true;
}

std::unique_ptr<Display> Display::open(const DisplaySettings& d, const Config& config, bool window, std::ostream& log) {
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // the signal pipe handles SIGINT and SIGTERM
  renderer_options(d, window);                    // the hints and driver, before SDL's video starts
  // The outputs are listed before any window opens; the renderers keep the
  // subsystem up (it is reference counted).
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    log << "fandeck: cannot open the display: SDL video: " << SDL_GetError() << '\n';
    return nullptr;
  }
  std::vector<Screen> screens;
  const bool opened = open_screens(d, config, window, screens, log);
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
  if (!opened) return nullptr;
  const Style upright = screens.front().renderer->style();
  return std::unique_ptr<Display>(new Display(std::move(screens), upright, d.debug_overlay));
}

Display::Display(std::vector<Screen> screens, Style upright, bool overlay)
    : screens_(std::move(screens)), upright_(upright), overlay_on_(overlay) {}

Display::~Display() = default;

void Display::invalidate() {
  for (Screen& s : screens_) s.dirty = true;
}

void Display::touched(std::size_t i, std::int64_t t_us) {
  if (i >= screens_.size()) return;
  Screen& s = screens_[i];
  if (!s.oldest_input_us) s.oldest_input_us = t_us;
  s.dirty = true;
}

std::uint64_t Display::frames_presented() const {
  std::uint64_t n = 0;
  for (const Screen& s : screens_) n += s.renderer->frames_presented();
  return n;
}

std::size_t Display::screen_of(std::uint32_t window_id) const {
  for (std::size_t i = 0; i < screens_.size(); ++i)
    if (screens_[i].renderer->window_id() == window_id) return i;
  return 0;
}

bool Display::pump(Tables& tables) {
  SDL_Event ev;
  bool running = true;
  while (SDL_PollEvent(&ev)) {
    switch (ev.type) {
      case SDL_QUIT: running = false; break;
      case SDL_WINDOWEVENT: window_event(ev, tables); break;
      case SDL_RENDER_TARGETS_RESET:  // the kept frames are gone: repaint them whole
        for (Screen& s : screens_) s.renderer->invalidate(), s.dirty = true;
        break;
      case SDL_RENDER_DEVICE_RESET:
        lost_ = "the render device was reset";
        running = false;
        break;
      case SDL_DISPLAYEVENT:
        for (const Screen& s : screens_)
          if (ev.display.event == SDL_DISPLAYEVENT_DISCONNECTED && static_cast<int>(ev.display.display) == s.display) {
            lost_ = "the display " + std::to_string(s.display) + " was disconnected";
            running = false;
          }
        break;
      case SDL_KEYDOWN:
        if (!key(ev, tables)) running = false;
        break;
      case SDL_MOUSEBUTTONDOWN:
      case SDL_MOUSEBUTTONUP:
      case SDL_MOUSEMOTION: mouse(ev, tables); break;
      default: break;  // SDL_FINGER*: the real touch input comes from Sources
    }
  }
  return running;
}

void Display::window_event(const SDL_Event& ev, Tables& tables) {
  const std::size_t i = screen_of(ev.window.windowID);
  Screen& s = screens_[i];
  if (ev.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && s.renderer->update_output_size())
    tables.resize(i, s.renderer->width(), s.renderer->height());
  s.dirty = true;
}

bool Display::key(const SDL_Event& ev, Tables& tables) {
  const std::size_t i = screen_of(ev.key.windowID);
  Table& table = tables.table(i);
  Fan& fan = table.fan();
  switch (ev.key.keysym.sym) {
    case SDLK_l: fan.set_lock(!fan.locked(), table.fan_now_us()); break;
    case SDLK_g: fan.set_grid(!fan.grid(), table.fan_now_us()); break;
    case SDLK_r:
      if (const int n = fan.blade_count()) fan.reorient(reorient_next_++ % n, table.fan_now_us());
      break;
    case SDLK_o: overlay_on_ = !overlay_on_; invalidate(); break;
    case SDLK_ESCAPE:
      if (screens_[i].renderer->target() == Target::window) return false;
      break;
    default: break;
  }
  table.poke();
  screens_[i].dirty = true;
  return true;
}

void Display::mouse(const SDL_Event& ev, Tables& tables) {
  // Development only: the mouse is one finger in a window. Events SDL
  // synthesised from touches (which=SDL_TOUCH_MOUSEID) never count.
  const std::size_t i = screen_of(ev.type == SDL_MOUSEMOTION ? ev.motion.windowID : ev.button.windowID);
  Screen& s = screens_[i];
  const Renderer& r = *s.renderer;
  if (r.target() != Target::window || ev.button.which == SDL_TOUCH_MOUSEID) return;
  if (ev.type == SDL_MOUSEMOTION && !s.mouse_down) return;
  const bool up = ev.type == SDL_MOUSEBUTTONUP;
  const int mx = ev.type == SDL_MOUSEMOTION ? ev.motion.x : ev.button.x;
  const int my = ev.type == SDL_MOUSEMOTION ? ev.motion.y : ev.button.y;
  Contact c;
  c.id = mouse_finger;
  c.state = ev.type == SDL_MOUSEBUTTONDOWN ? ContactState::down : up ? ContactState::up : ContactState::move;
  c.nx = std::clamp(mx * r.pixel_density() / r.width(), 0.0f, 1.0f);
  c.ny = std::clamp(my * r.pixel_density() / r.height(), 0.0f, 1.0f);
  c.x_mm = c.nx * 520;  // a mouse has no size: pretend a 24" screen
  c.y_mm = c.ny * 290;
  s.mouse_down = !up;
  tables.feed(i, TouchFrame{monotonic_us(), {c}});
  s.dirty = true;
}

FanSnapshot Display::nothing() {
  FanSnapshot s;  // no blade, and the cover far off any canvas
  s.cover.attached = false;
  s.cover.pivot = {-1e5f, -1e5f};
  s.cover.tip = {-1e5f + 1, -1e5f};
  s.cover.width_px = 1;
  return s;
}

}  // namespace fandeck
