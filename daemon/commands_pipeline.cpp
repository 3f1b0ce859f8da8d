// fandeck run | replay | demo: the whole pipeline.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "daemon/attract.h"
#include "daemon/commands.h"
#include "daemon/libinput_seat.h"
#include "daemon/replay.h"
#include "daemon/run.h"

namespace fandeck {

namespace {

bool display_available() {
  if (const char* d = std::getenv("SDL_VIDEODRIVER")) return std::string(d) != "offscreen" && std::string(d) != "dummy";
  return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") || std::filesystem::exists("/dev/dri/card0");
}

bool touchscreen_available() {
  std::ostringstream out, err;
  list_touch_devices(out, err);
  return !out.str().empty();
}

bool load(const std::string& path, Config& into, std::ostream& err) {
  if (path.empty()) return true;
  ConfigLoad l = load_config(path);
  if (!l) {
    err << l.error << '\n';
    return false;
  }
  into = *l.config;
  return true;
}

void add_rotation_option(CLI::App* app, int& degrees) {
  app->add_option("--rotation", degrees, "degrees clockwise the picture is turned on the panel (overrides [display] rotation)")
      ->check(CLI::IsMember({0, 90, 180, 270}));
}

CLI::IsMember renderers() { return CLI::IsMember({"gpu", "cpu", "auto"}); }

void add_run_command(CLI::App& app, int* result) {
  static RunOptions run_opt;
  auto* r = app.add_subcommand("run", "Run the kiosk: live touch input, the fan, full screen");
  r->add_option("--config", run_opt.config_path, "configuration file (default: /etc/fandeck/fandeck.toml if present)");
  r->add_option("--control", run_opt.control_path, "control socket path (overrides the configuration)");
  r->add_flag("--window", run_opt.window, "a development window instead of full screen");
  r->add_option("--exit-after-ms", run_opt.exit_after_ms, "stop by itself after this long (tests)");
  r->add_option("--renderer", run_opt.renderer, "gpu, cpu or auto (default: [display] renderer, auto)")->check(renderers());
  r->add_option("--touch-recording", run_opt.touch_recordings,
                "play FILE as a touchscreen instead of the live ones, into the table its device maps to (repeatable; tests)");
  r->callback([result] { *result = run(run_opt, std::cerr); });
}

void add_replay_command(CLI::App& app, int* result) {
  static ReplayOptions rp;
  static std::string rp_config, rp_size;
  auto* p = app.add_subcommand("replay", "Run the pipeline on a recording");
  add_input_args(p, rp.input);
  p->add_option("--config", rp_config, "configuration file (catalogue, fan, gestures, calibration)");
  p->add_flag("--headless", rp.headless, "no window: render offscreen");
  p->add_option("--renderer", rp.renderer, "gpu, cpu or auto (default: [display] renderer, auto)")->check(renderers());
  p->add_option("--size", rp_size, "screen size WxH in pixels (default 1920x1080)");
  auto* speed = p->add_option("--speed", rp.speed, "replay speed (1 = real time)");
  p->add_flag("--fast", rp.fast, "as fast as possible")->excludes(speed);
  p->add_flag("--until-rest", rp.until_rest, "after the last event, go on until the fan is at rest");
  p->add_option("--fps", rp.fps, "frames per simulated second for --frames-dir and --trace-states (default 60)")
      ->check(CLI::Range(1, 1000));
  p->add_option("--screenshot", rp.screenshot, "save the last frame as PNG");
  p->add_option("--frames-dir", rp.frames_dir, "save every frame as PNG into DIR");
  p->add_option("--dump-state", rp.dump_state, "write the fan's final state as JSON");
  p->add_option("--trace-states", rp.trace_states, "write the fan's state at every frame as JSON lines");
  p->add_option("--tuio", rp.tuio, "also send every touch frame as TUIO 1.1 to HOST:PORT (UDP)");
  static int rp_rotation = -1;
  add_rotation_option(p, rp_rotation);
  p->callback([result] {
    if (!load(rp_config, rp.config, std::cerr)) { *result = exit_bad_input; return; }
    if (rp_rotation >= 0) rp.config.display.rotation = rp_rotation;
    if (!rp_size.empty()) {
      double w = 0, h = 0;
      if (!parse_size(rp_size, w, h)) {
        std::cerr << "--size: must be WxH in pixels, got '" << rp_size << "'\n";
        *result = exit_bad_input;
        return;
      }
      rp.width = static_cast<int>(w);
      rp.height = static_cast<int>(h);
    }
    *result = replay(rp, std::cout, std::cerr);
  });
}

// The recorded tour to PNGs: scene 0 (tour-scene0.yml, replayed with magic
// off), then scenes 1 to 5 (tour.yml, magic on), one numbered sequence of
// frames. Both were recorded for 1920x1080, the default size.
int replay_tour(const std::string& renderer, int rotation, int fps, const std::string& out_dir) {
  ReplayOptions scene0, tour;
  scene0.input.path = bundled_recording("tour-scene0.yml");
  tour.input.path = bundled_tour();
  if (scene0.input.path.empty() || tour.input.path.empty()) {
    std::cerr << "fandeck demo: the bundled tour recording is missing\n";
    return exit_failure;
  }
  for (ReplayOptions* o : {&scene0, &tour}) {
    o->headless = o->fast = o->until_rest = true;
    o->renderer = renderer;
    if (rotation >= 0) o->config.display.rotation = rotation;
    o->fps = fps;
    o->frames_dir = out_dir + "/frames";
  }
  scene0.config.fan.magic = false;  // the paper's scene 0: natural constraints only
  tour.screenshot = out_dir + "/tour.png";
  tour.dump_state = out_dir + "/state.json";
  std::cerr << "fandeck demo: no touchscreen and display here; replaying " << scene0.input.path << " (magic off) and "
            << tour.input.path << '\n';
  std::ostringstream quiet;
  ReplayResult first;
  if (const int failed = replay(scene0, quiet, std::cerr, &first); failed != exit_ok) return failed;
  tour.first_frame = first.frames;
  const int code = replay(tour, quiet, std::cerr);
  if (code == exit_ok)
    std::cout << "fandeck demo: " << std::filesystem::absolute(tour.screenshot).string() << "\n"
              << "fandeck demo: frames in " << std::filesystem::absolute(tour.frames_dir).string() << "\n";
  return code;
}

void add_demo_command(CLI::App& app, int* result) {
  static std::string demo_out = "fandeck-demo";
  static bool demo_headless = false;
  static std::string demo_renderer;
  auto* d = app.add_subcommand("demo", "Live with a touchscreen and a display; otherwise replay the bundled tour to PNGs");
  d->add_option("--out", demo_out, "where the headless tour writes its pictures (default ./fandeck-demo)");
  d->add_flag("--headless", demo_headless, "always the recorded tour, offscreen");
  d->add_option("--renderer", demo_renderer, "gpu, cpu or auto (default auto: the GPU headless where it can)")->check(renderers());
  static int demo_rotation = -1;
  add_rotation_option(d, demo_rotation);
  static int demo_fps = 30;
  d->add_option("--fps", demo_fps, "frames per second of the recorded tour's pictures (default 30)")
      ->check(CLI::Range(1, 120));
  d->callback([result] {
    if (!demo_headless && display_available() && touchscreen_available()) {
      RunOptions live;
      live.window = true;
      live.rotation = demo_rotation;
      live.control_path = "/tmp/fandeck-demo-control";
      live.renderer = demo_renderer;
      *result = run(live, std::cerr);
      return;
    }
    *result = replay_tour(demo_renderer, demo_rotation, demo_fps, demo_out);
  });
}

}  // namespace

void add_pipeline_commands(CLI::App& app, int* result) {
  add_run_command(app, result);
  add_replay_command(app, result);
  add_demo_command(app, result);
}

}  // namespace fandeck
