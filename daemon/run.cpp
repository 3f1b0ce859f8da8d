#include "daemon/run.h"

#include <SDL.h>
#include <poll.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>
#include <time.h>

#include "daemon/commands.h"
#include "daemon/config.h"
#include "daemon/control.h"
#include "daemon/control_signals.h"
#include "daemon/evdev_source.h"
#include "daemon/gesture_json.h"
#include "daemon/libinput_seat.h"
#include "daemon/notify.h"
#include "daemon/present_latency.h"
#include "daemon/settings.h"
#include "daemon/snapshot_json.h"
#include "daemon/table.h"
#include "renderer/renderer.h"

namespace fandeck {

namespace {

std::int64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

constexpr int sdl_pump_ms = 250;   // idle wake-ups to keep the window responsive
constexpr int retry_device_ms = 1000;
constexpr std::int32_t mouse_finger = 1 << 30;  // the development mouse's contact id

// The control socket's commands, executed on the table.
class Commands : public ControlHandler {
 public:
  Commands(Table& table, Renderer& renderer, LiveConfig& config, std::ostream& log, bool& reload,
           const PresentLatency& latency)
      : table_(table), renderer_(renderer), config_(config), log_(log), reload_(reload), latency_(latency) {}

  nlohmann::json handle(const ControlCommand& c) override {
    Fan& fan = table_.fan();
    const std::int64_t t = table_.fan_now_us();
    if (c.verb == ControlCommand::Verb::state) {  // a question changes nothing: no frame for it
      return {{"ok", true}, {"state", to_json(table_.snapshot())},
              {"latency_ms", {{"p50", latency_.p50()}, {"p99", latency_.p99()}}},
              {"frames_presented", renderer_.frames_presented()}};
    }
    changed_ = true;
    table_.poke();
    const Part cover{Part::Kind::cover, -1, -1};
    switch (c.verb) {
      // A tap on the cover toggles; open and close only tap when needed.
      case ControlCommand::Verb::open: if (fan.open() < 0.5f) fan.tap(cover, t); break;
      case ControlCommand::Verb::close: if (fan.open() >= 0.5f) fan.tap(cover, t); break;
      case ControlCommand::Verb::lock:
        if (!fan.set_lock(c.on, t)) return {{"ok", false}, {"error", "the lock is not available"}};
        break;
      case ControlCommand::Verb::grid: fan.set_grid(c.on, t); break;
      case ControlCommand::Verb::reorient:
        if (c.id < 0 || c.id >= fan.blade_count())
          return {{"ok", false}, {"error", "no blade " + std::to_string(c.id)}};
        if (!fan.reorient(c.id, t)) return {{"ok", false}, {"error", "cannot re-orient to blade " + std::to_string(c.id)}};
        break;
      case ControlCommand::Verb::state: break;  // answered above
      case ControlCommand::Verb::screenshot: {
        std::string why;
        renderer_.draw(table_.snapshot());
        if (!renderer_.save_png(c.path, &why)) return {{"ok", false}, {"error", c.path + ": " + why}};
        return {{"ok", true}, {"path", c.path}};
      }
      case ControlCommand::Verb::reload: {
        auto r = config_.reload();
        if (!r.applied) {
          log_ << r.error << " (keeping the running configuration)\n";
          return {{"ok", false}, {"error", r.error}};
        }
        reload_ = true;
        break;
      }
      case ControlCommand::Verb::subscribe: break;  // the server streams gestures
    }
    return {{"ok", true}};
  }

 private:
  Table& table_;
  Renderer& renderer_;
  LiveConfig& config_;
  std::ostream& log_;
  bool& reload_;
  const PresentLatency& latency_;

 public:
  bool changed_ = false;  // a command acted on the fan: draw and step again
};

std::unique_ptr<TouchSource> open_touch(const TouchSettings& t, std::ostream& log) {
  try {
    if (t.backend == TouchBackend::libevdev) {
      if (t.device.empty() || !std::filesystem::exists(t.device)) return nullptr;
      return std::make_unique<EvdevSource>(t.device);
    }
    return std::make_unique<LibinputSource>(t.seat);
  } catch (const std::exception& e) {
    log << "fandeck: touch input: " << e.what() << '\n';
    return nullptr;
  }
}

Config initial_config(const RunOptions& o, std::ostream& log, std::string& path, bool& ok) {
  ok = true;
  path = o.config_path;
  if (path.empty() && std::filesystem::exists(default_config_path())) path = default_config_path();
  if (path.empty()) {
    log << "fandeck: no configuration file; using the built-in defaults\n";
    return default_config();
  }
  ConfigLoad load = load_config(path);
  if (!load) {
    log << load.error << '\n';
    ok = false;
    return default_config();
  }
  return *load.config;
}

}  // namespace

int run(const RunOptions& o, std::ostream& log) {
  // Signals first: SDL only installs its own where none is set.
  SignalPipe signals({SIGHUP, SIGTERM, SIGINT});
  ServiceNotifier notify;
  std::string config_path;
  bool config_ok = true;
  Config initial = initial_config(o, log, config_path, config_ok);
  if (!config_ok) return exit_bad_input;
  LiveConfig config(config_path, initial);
  const Config& cfg = config.current();

  // One touch source: ours. SDL must not turn touches into mouse events (or
  // the reverse), and its own finger events are ignored below.
  SDL_SetHint(SDL_HINT_TOUCH_MOUSE_EVENTS, "0");
  SDL_SetHint(SDL_HINT_MOUSE_TOUCH_EVENTS, "0");
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  if (!cfg.display.driver.empty() && !SDL_getenv("SDL_VIDEODRIVER"))
    SDL_setenv("SDL_VIDEODRIVER", cfg.display.driver.c_str(), 1);
  RendererOptions ropt;
  ropt.target = cfg.display.fullscreen && !o.window ? Target::fullscreen : Target::window;
  ropt.width = cfg.display.width;
  ropt.height = cfg.display.height;
  ropt.vsync = cfg.display.vsync;
  parse_backend(o.renderer.empty() ? cfg.display.renderer : o.renderer, ropt.backend);
  std::string why;
  auto renderer = Renderer::create(ropt, &why);
  if (!renderer) {
    log << "fandeck: cannot open the display: " << why << '\n';
    return exit_failure;
  }
  log << "fandeck: " << describe_backend(*renderer) << '\n';
  Table table(table_options(cfg, renderer->width(), renderer->height()));
  bool overlay_on = cfg.display.debug_overlay;

  std::unique_ptr<ControlServer> control;
  try {
    control = std::make_unique<ControlServer>(o.control_path.empty() ? cfg.control.socket : o.control_path);
  } catch (const std::exception& e) {
    log << "fandeck: control socket: " << e.what() << '\n';
    return exit_failure;
  }
  table.on_gesture = [&](const Gesture& g) {
    if (control->subscriber_count())
      control->publish(to_json(g, {renderer->width(), renderer->height()}).dump(), monotonic_us() / 1000);
  };
  bool reload = false;
  PresentLatency latency;
  std::int64_t oldest_input_us = 0;  // the oldest touch event not yet on screen
  Commands commands(table, *renderer, config, log, reload, latency);

  std::unique_ptr<TouchSource> touch = open_touch(cfg.touch, log);
  bool said_waiting = false;
  std::int64_t next_retry_us = 0;

  table.advance_to(monotonic_us());
  renderer->draw(table.snapshot());
  renderer->present();
  notify.ready();  // the display is up and the first frame is on it
  notify.status("running");
  log << "fandeck: running on " << renderer->width() << "x" << renderer->height() << ", control socket "
      << control->path() << '\n';

  const std::int64_t start_us = monotonic_us();
  bool dirty = true, quit = false, mouse_down = false;
  constexpr std::int64_t frame_us = 1'000'000 / 60;
  std::int64_t last_draw_us = 0;
  double fps = 60;  // smoothed, for the overlay
  int reorient_next = 0;
  std::vector<TouchFrame> frames;
  while (!quit) {
    std::int64_t now = monotonic_us();
    if (o.exit_after_ms >= 0 && now - start_us >= o.exit_after_ms * 1000LL) break;
    if ((!touch || !touch->connected()) && now >= next_retry_us) {
      if (!touch || cfg.touch.backend == TouchBackend::libevdev) touch = open_touch(cfg.touch, log);
      if ((!touch || !touch->connected()) && !said_waiting) {
        log << "fandeck: no touchscreen yet; waiting for one to be plugged in\n";
        said_waiting = true;
      }
      if (touch && touch->connected() && said_waiting) {
        log << "fandeck: touchscreen " << touch->describe() << '\n';
        said_waiting = false;
      }
      next_retry_us = now + retry_device_ms * 1000LL;
    }

    // Sleep until something happens, or at once while the fan moves.
    const bool busy = dirty || !table.at_rest();
    // Moving: a frame every 1/60 s at most (vsync paces a real display;
    // this keeps the offscreen driver from spinning).
    int timeout = busy ? static_cast<int>(std::max<std::int64_t>(0, (last_draw_us + frame_us - now) / 1000)) : sdl_pump_ms;
    auto bound = [&](std::int64_t ms) { if (ms >= 0 && (timeout < 0 || ms < timeout)) timeout = static_cast<int>(ms); };
    bound(control->next_timeout_ms(now / 1000));
    if (auto d = table.next_deadline()) bound(std::max<std::int64_t>(0, (*d - now) / 1000));
    if (auto w = notify.watchdog_due_in_us(now); w >= 0) bound(w / 1000);
    std::vector<pollfd> fds{{signals.fd(), POLLIN, 0}};
    if (touch) fds.push_back({touch->fd(), POLLIN, 0});
    auto cfds = control->poll_fds();
    fds.insert(fds.end(), cfds.begin(), cfds.end());
    ::poll(fds.data(), fds.size(), timeout);
    now = monotonic_us();
    // Bring the table to now before anything acts on it, so a command or a
    // key after an idle spell happens now, not when it fell asleep (at rest
    // this costs nothing: the idle time is skipped, not stepped).
    table.advance_to(now);

    if (fds[0].revents & POLLIN) {
      if (signals.take(SIGTERM) || signals.take(SIGINT)) quit = true;
      if (signals.take(SIGHUP)) {
        notify.reloading();
        auto r = config.reload();
        if (r.applied) reload = true;
        else log << r.error << " (keeping the running configuration)\n";
        notify.ready();
      }
    }
    if (touch && fds.size() > 1 && (fds[1].revents & POLLIN)) {
      frames.clear();
      touch->read(frames);
      for (const TouchFrame& f : frames) table.feed(f);
      if (!frames.empty()) {
        dirty = true;
        // The kernel's stamp, on CLOCK_MONOTONIC like monotonic_us().
        if (!oldest_input_us) oldest_input_us = frames.front().t_us;
      }
    }
    control->handle_ready(fds, now / 1000, commands);
    if (commands.changed_) {
      commands.changed_ = false;
      dirty = true;
    }

    SDL_Event ev;
    while (SDL_PollEvent(&ev)) {
      switch (ev.type) {
        case SDL_QUIT: quit = true; break;
        case SDL_WINDOWEVENT:
          if (ev.window.event == SDL_WINDOWEVENT_SIZE_CHANGED && renderer->update_output_size())
            table.resize(renderer->width(), renderer->height());
          dirty = true;
          break;
        case SDL_KEYDOWN:
          switch (ev.key.keysym.sym) {
            case SDLK_l: table.fan().set_lock(!table.fan().locked(), table.fan_now_us()); break;
            case SDLK_g: table.fan().set_grid(!table.fan().grid(), table.fan_now_us()); break;
            case SDLK_r: {
              const int n = table.fan().blade_count();
              if (n) table.fan().reorient(reorient_next++ % n, table.fan_now_us());
              break;
            }
            case SDLK_o: overlay_on = !overlay_on; break;
            case SDLK_ESCAPE: if (ropt.target == Target::window) quit = true; break;
            default: break;
          }
          table.poke();
          dirty = true;
          break;
        case SDL_MOUSEBUTTONDOWN:
        case SDL_MOUSEBUTTONUP:
        case SDL_MOUSEMOTION: {
          // Development only: the mouse is one finger in a window. Events SDL
          // synthesised from touches (which=SDL_TOUCH_MOUSEID) never count.
          if (ropt.target != Target::window || ev.button.which == SDL_TOUCH_MOUSEID) break;
          if (ev.type == SDL_MOUSEMOTION && !mouse_down) break;
          const bool up = ev.type == SDL_MOUSEBUTTONUP;
          const int mx = ev.type == SDL_MOUSEMOTION ? ev.motion.x : ev.button.x;
          const int my = ev.type == SDL_MOUSEMOTION ? ev.motion.y : ev.button.y;
          Contact c;
          c.id = mouse_finger;
          c.state = ev.type == SDL_MOUSEBUTTONDOWN ? ContactState::down : up ? ContactState::up : ContactState::move;
          c.nx = std::clamp(mx * renderer->pixel_density() / renderer->width(), 0.0f, 1.0f);
          c.ny = std::clamp(my * renderer->pixel_density() / renderer->height(), 0.0f, 1.0f);
          c.x_mm = c.nx * 520;  // a mouse has no size: pretend a 24" screen
          c.y_mm = c.ny * 290;
          mouse_down = !up;
          table.feed(TouchFrame{monotonic_us(), {c}});
          dirty = true;
          break;
        }
        default: break;  // SDL_FINGER*: the real touch input comes from our source
      }
    }
    if (reload) {
      reload = false;
      table.reconfigure(table_options(config.current(), renderer->width(), renderer->height()));
      log << "fandeck: configuration reloaded from " << config.path() << '\n';
      dirty = true;
    }
    notify.watchdog(now);

    if (dirty || !table.at_rest()) {
      table.advance_to(monotonic_us());
      Overlay ov = table.overlay();
      if (overlay_on) {
        const std::int64_t t = monotonic_us();
        if (last_draw_us > 0 && t > last_draw_us) fps = 0.9 * fps + 0.1 * (1e6 / static_cast<double>(t - last_draw_us));
        ov.fps = fps;
        ov.latency_ms = latency.p50(), ov.latency_p99_ms = latency.p99();
      }
      renderer->draw(table.snapshot(), overlay_on ? &ov : nullptr);
      renderer->present();  // waits for vsync on a real display
      last_draw_us = monotonic_us();
      if (oldest_input_us) latency.record(static_cast<double>(last_draw_us - oldest_input_us) / 1000.0);
      oldest_input_us = 0;
      dirty = false;
    }
  }
  notify.stopping();
  log << "fandeck: stopping\n";
  return exit_ok;
}

}  // namespace fandeck
