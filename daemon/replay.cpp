#include "daemon/replay.h"

#include <stdlib.h>

#include <linux/input.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <thread>

#include "daemon/commands.h"
#include "daemon/rotation.h"
#include "daemon/settings.h"
#include "daemon/snapshot_json.h"
#include "daemon/table.h"
#include "daemon/tuio.h"
#include "renderer/renderer.h"

namespace fandeck {

namespace {

bool write_text(const std::string& path, const std::string& text, std::ostream& err) {
  std::ofstream f(path);
  f << text << '\n';
  if (!f) err << path << ": cannot write\n";
  return static_cast<bool>(f);
}

// The window or offscreen canvas (when anything is drawn) and --frames-dir.
int open_output(const ReplayOptions& o, const Table& table, std::unique_ptr<Renderer>& renderer, std::ostream& err) {
  const bool draws = !o.headless || !o.screenshot.empty() || !o.frames_dir.empty();
  if (draws) {
    RendererOptions ropt;
    ropt.target = o.headless ? Target::offscreen : Target::window;
    ropt.width = o.width;
    ropt.height = o.height;
    ropt.title = "fandeck replay: " + o.input.path;
    parse_backend(o.renderer.empty() ? o.config.display.renderer : o.renderer, ropt.backend);
    // Headless on the GPU needs no display: SDL's offscreen driver (EGL).
    if (o.headless && ropt.backend != Backend::cpu) setenv("SDL_VIDEODRIVER", "offscreen", 0);
    std::string why;
    renderer = Renderer::create(ropt, &why);
    if (!renderer) {
      err << "fandeck replay: cannot open the display: " << why << " (use --headless)\n";
      return exit_failure;
    }
    if (ropt.backend == Backend::automatic && renderer->backend() == Backend::cpu)
      err << "fandeck replay: " << describe_backend(*renderer) << '\n';
    renderer->style() = on_output(renderer->style(), table.options().rotation);
  }
  if (!o.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.frames_dir, ec);
    if (ec) {
      err << o.frames_dir << ": " << ec.message() << '\n';
      return exit_failure;
    }
  }
  return exit_ok;
}

// The frames' simulated instants and everything shown or written at each.
struct FrameOutputs {
  FrameOutputs(const ReplayOptions& options, Table& t) : o(options), table(t) {}
  const ReplayOptions& o;
  Table& table;
  std::unique_ptr<Renderer> renderer;
  std::ofstream trace;  // --trace-states: one JSON line per frame
  std::size_t frame_no = 0;

  int open(std::ostream& err) {
    if (const int failed = open_output(o, table, renderer, err); failed != exit_ok) return failed;
    if (!o.trace_states.empty()) {
      trace.open(o.trace_states);
      if (!trace) {
        err << o.trace_states << ": cannot write\n";
        return exit_failure;
      }
    }
    return exit_ok;
  }

  // The frame at `t_ms` on the recording's clock (`done`: the last one).
  int frame(double t_ms, bool done, std::ostream& err) {
    if (trace.is_open()) {
      nlohmann::ordered_json line;
      line["t_ms"] = std::round(t_ms * 1000) / 1000;
      line["fan"] = to_json(table.snapshot())["fan"];
      trace << line.dump() << '\n';
      if (!trace) {
        err << o.trace_states << ": cannot write\n";
        return exit_failure;
      }
    }
    if (!renderer || (o.frames_dir.empty() && o.headless && !done)) return exit_ok;
    // The fan lives on the upright screen; the output shows it turned.
    const Rotation r = table.options().rotation;
    Overlay ov = on_output(table.overlay(), r, o.width, o.height);
    renderer->draw(on_output(table.snapshot(), r, o.width, o.height), o.config.display.debug_overlay ? &ov : nullptr);
    if (!o.frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame-%05zu.png", o.first_frame + frame_no);
      std::string why;
      if (!renderer->save_png(o.frames_dir + name, &why)) {
        err << o.frames_dir << name << ": " << why << '\n';
        return exit_failure;
      }
    }
    if (!o.headless) renderer->present();
    ++frame_no;
    return exit_ok;
  }

  int finish(std::int64_t t0, std::ostream& out, std::ostream& err) {
    if (!o.screenshot.empty()) {
      std::string why;
      if (!renderer->save_png(o.screenshot, &why)) {
        err << o.screenshot << ": " << why << '\n';
        return exit_failure;
      }
      out << o.screenshot << '\n';
    }
    if (!o.dump_state.empty()) {
      FanSnapshot s = table.snapshot();
      s.t_ms = static_cast<double>(table.now_us() - t0) / 1000.0;
      if (!write_text(o.dump_state, to_json(s).dump(), err)) return exit_failure;
    }
    return exit_ok;
  }
};

}  // namespace

int replay(const ReplayOptions& o, std::ostream& out, std::ostream& err, ReplayResult* result) {
  Recording rec;
  std::vector<TouchFrame> frames;
  try {
    DecoderOptions dopt;
    rec = open_recording(o.input, dopt);
    frames = decode_all(rec.device, rec.events, dopt);
  } catch (const InputError& e) {
    err << e.what() << '\n';
    return exit_bad_input;
  }
  if (rec.damage) err << *rec.damage << " (replaying the events before it)\n";

  Table table(table_options(o.config, o.width, o.height));
  std::unique_ptr<TuioSender> tuio;
  try {
    if (!o.tuio.empty()) tuio = std::make_unique<TuioSender>(o.tuio);
  } catch (const std::exception& e) {
    err << "--tuio: " << e.what() << '\n';
    return exit_bad_input;
  }
  auto feed = [&](const TouchFrame& f) {
    table.feed(f);
    if (tuio) tuio->send(f, [&](const Contact& c) { return table.normalised(c.nx, c.ny); });
  };
  FrameOutputs output(o, table);
  if (const int failed = output.open(err); failed != exit_ok) return failed;

  // The recording's span: up to its last event, touch data or not.
  const std::int64_t t0 = rec.events.empty() ? 0 : rec.events.front().t_us;
  const std::int64_t t_end = rec.events.empty() ? 0 : rec.events.back().t_us;
  const std::int64_t fps = std::max(1, o.fps);
  const auto wall0 = std::chrono::steady_clock::now();
  std::size_t next = 0;
  table.advance_to(t0);
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t = t0 + k * 1'000'000 / fps;  // no drift at fps that do not divide a second
    const std::int64_t target = o.until_rest ? t : std::min(t, t_end);
    while (next < frames.size() && frames[next].t_us <= target) feed(frames[next++]);
    table.advance_to(target);
    const bool done = target >= t_end && (!o.until_rest || table.at_rest() || target - t_end > 60'000'000);
    if (const int failed = output.frame(static_cast<double>(target - t0) / 1000.0, done, err); failed != exit_ok)
      return failed;
    if (done) break;
    if (!o.fast && o.speed > 0)
      std::this_thread::sleep_until(wall0 + std::chrono::microseconds(static_cast<std::int64_t>((t - t0) / o.speed)));
  }
  if (result) result->frames = output.frame_no;
  if (const int failed = output.finish(t0, out, err); failed != exit_ok) return failed;
  return rec.damage ? exit_bad_input : exit_ok;
}

}  // namespace fandeck
