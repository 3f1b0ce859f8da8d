// bench-render [--frames N] [--renderer cpu|gpu|auto] [--size WxH] [--sample PNG] [--shade-costs]: the cost
// of one frame of a 12-blade fan whose blades each carry 8 sub-blades (one
// bloomed, the others' children beneath them: "fan") and of the worst case,
// all 96 sub-blades bloomed ("bloomed"), at 1920x1080 and 3840x2160, on the
// CPU rasteriser and the GPU path. Every frame the whole fan turns (by
// +-0.5 degrees about its rivet, alternately): every shape moves, the worst
// case for the GPU's partial repaint. GPU figures include the GPU's work:
// every frame ends with glFinish. Headless: SDL_VIDEODRIVER defaults to
// offscreen (Mesa's llvmpipe where there is no GPU). Prints one JSON object:
//   {"results":[{"renderer","size","scene","ms_mean","ms_p50","ms_p99",
//                "cpu_submit_ms_mean","cpu_ms_mean" (process CPU time: llvmpipe's too),
//                "overlay_ms_mean",
//                "repaint_pct"        share of the screen repainted per frame,
//                "full_ms_mean"       each frame repainted whole (Renderer::invalidate),
//                "still_ms_mean"      the same frame drawn again (nothing changed)}...],
//    "frames", "font", "gpu_device"}
// --sample also writes a picture of a plausible open fan at 1280x800.
// --shade-costs prints only {"shade_costs":{...}}: what a piece costs the GL
// underneath by its pixels, edges and triangles (bench/render/shade_costs.h).
#include <stdlib.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/render/shade_costs.h"
#include "renderer/renderer.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

struct Stats {
  double mean_ms, p50_ms, p99_ms;
  double submit_ms;  // of which our own CPU work: draw() before the GPU finishes
  double cpu_ms;     // the process's CPU time (llvmpipe's threads too): steadier than wall time on a busy box
};

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

enum class Motion { turning, full, still };

// Frames of `fan`, turning (or repainted whole, or unchanged), after one to
// warm the caches as in steady state.
Stats measure(Renderer& r, const FanSnapshot& fan, const Overlay* overlay, int frames, Motion motion,
              double* repaint_pct = nullptr) {
  const FanSnapshot pose[2] = {sample::turned(fan, 0.5f), sample::turned(fan, -0.5f)};
  std::vector<double> ms;
  double submit = 0, repainted = 0;
  r.draw(pose[1], overlay);
  r.finish();
  const double cpu0 = process_cpu_ms();
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (motion == Motion::full) r.invalidate();
    r.draw(pose[motion == Motion::still ? 1 : i % 2], overlay);
    repainted += static_cast<double>(r.repainted_px());
    submit += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    r.finish();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  const double cpu = (process_cpu_ms() - cpu0) / frames;
  if (repaint_pct) *repaint_pct = 100.0 * repainted / frames / (static_cast<double>(r.width()) * r.height());
  std::sort(ms.begin(), ms.end());
  double sum = 0;
  for (double v : ms) sum += v;
  auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))]; };
  return {sum / ms.size(), at(0.5), at(0.99), submit / ms.size(), cpu};
}

// One renderer, one size: both scenes. False when the renderer cannot start.
bool bench_size(Backend backend, int w, int h, int frames, nlohmann::json& results, nlohmann::json& out) {
  RendererOptions opt;
  opt.backend = backend;
  opt.width = w, opt.height = h;
  std::string error;
  auto r = Renderer::create(opt, &error);
  if (!r) {
    out["gpu_skipped"] = error;
    return false;
  }
  out["font"] = r->font_path();
  if (r->backend() == Backend::gpu) out["gpu_device"] = r->device_name();
  const FanSnapshot fan = sample::open_fan(w, h, 12, 8, 120, 5);
  const FanSnapshot bloomed = sample::open_fan(w, h, 12, 8, 120, sample::kAllBloomed);
  Overlay overlay;
  overlay.touches = {{1, {w * 0.47f, h * 0.46f}}, {2, {w * 0.57f, h * 0.57f}}};
  overlay.gesture = "drag";
  overlay.fps = 60, overlay.latency_ms = 7.5;
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  for (const auto* scene : {"fan", "bloomed"}) {
    const FanSnapshot& f = std::strcmp(scene, "fan") == 0 ? fan : bloomed;
    double repaint = 0;
    const Stats s = measure(*r, f, nullptr, frames, Motion::turning, &repaint);
    const Stats o = measure(*r, f, &overlay, std::max(1, frames / 4), Motion::turning);
    const Stats full = measure(*r, f, nullptr, std::max(1, frames / 4), Motion::full);
    const Stats still = measure(*r, f, nullptr, std::max(1, frames / 4), Motion::still);
    results.push_back({{"renderer", backend_name(r->backend())}, {"size", size}, {"scene", scene},
                       {"ms_mean", s.mean_ms}, {"ms_p50", s.p50_ms}, {"ms_p99", s.p99_ms}, {"cpu_submit_ms_mean", s.submit_ms}, {"cpu_ms_mean", s.cpu_ms},
                       {"overlay_ms_mean", o.mean_ms}, {"repaint_pct", repaint}, {"full_ms_mean", full.mean_ms},
                       {"still_ms_mean", still.mean_ms}});
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  std::string sample, only, size_only;
  bool costs = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--sample") && i + 1 < argc) sample = argv[++i];
    else if (!std::strcmp(argv[i], "--renderer") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc) size_only = argv[++i];
    else if (!std::strcmp(argv[i], "--shade-costs")) costs = true;
    else {
      std::fprintf(stderr,
                   "usage: bench-render [--frames N] [--renderer cpu|gpu|auto] [--size WxH] [--sample PNG] [--shade-costs]\n");
      return 2;
    }
  }
  Backend which = Backend::automatic;
  if (!only.empty() && !parse_backend(only, which)) {
    std::fprintf(stderr, "bench-render: --renderer: expected cpu, gpu or auto, got '%s'\n", only.c_str());
    return 2;
  }
  setenv("SDL_VIDEODRIVER", "offscreen", 0);  // headless unless told otherwise
  if (costs) {
    std::printf("%s\n", nlohmann::json{{"shade_costs", bench::shade_costs()}}.dump().c_str());
    return 0;
  }
  nlohmann::json out{{"frames", frames}}, results = nlohmann::json::array();
  const std::pair<int, int> sizes[2] = {{1920, 1080}, {3840, 2160}};
  for (Backend b : {Backend::cpu, Backend::gpu}) {
    if (which != Backend::automatic && which != b) continue;
    for (auto [w, h] : sizes)
      if (!size_only.empty() && size_only != std::to_string(w) + "x" + std::to_string(h)) continue;
      else if (!bench_size(b, w, h, frames, results, out)) break;
  }
  out["results"] = results;

  if (!sample.empty()) {
    RendererOptions so;
    so.width = 1280, so.height = 800;
    std::string error;
    auto s = Renderer::create(so, &error);
    if (!s) {
      std::fprintf(stderr, "bench-render: %s\n", error.c_str());
      return 1;
    }
    s->draw(sample::open_fan(1280, 800, 12, 6, 120, 7));
    if (!s->save_png(sample, &error)) {
      std::fprintf(stderr, "bench-render: %s\n", error.c_str());
      return 1;
    }
    out["sample"] = sample;
  }
  std::printf("%s\n", out.dump().c_str());
  return 0;
}
