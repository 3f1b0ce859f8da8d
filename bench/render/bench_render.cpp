// bench-render [--frames N] [--sample PNG]: draws a 1920x1080 offscreen frame of
// a 12-blade fan whose blades each carry 8 sub-blades (one blade bloomed, the
// others' children hidden beneath them), with and without the debug overlay;
// the same fan with no children; and the worst case with all 96 sub-blades
// bloomed and visible. Prints per-frame times (ms) as one JSON object.
// --sample also writes a picture of a plausible open fan (12 blades over 120
// degrees, one bloomed, cover on top) at 1280x800.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/renderer.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

struct Stats {
  double mean_ms, p50_ms, p99_ms;
};

Stats measure(Renderer& r, const FanSnapshot& fan, const Overlay* overlay, int frames) {
  std::vector<double> ms;
  r.draw(fan, overlay);  // warm the label cache, as in steady state
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    r.draw(fan, overlay);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0;
  for (double v : ms) sum += v;
  auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))]; };
  return {sum / ms.size(), at(0.5), at(0.99)};
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  std::string sample;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--sample") && i + 1 < argc) sample = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench-render [--frames N] [--sample PNG]\n");
      return 2;
    }
  }
  std::string error;
  RendererOptions opt;
  opt.width = 1920, opt.height = 1080;
  auto r = Renderer::create(opt, &error);
  if (!r) {
    std::fprintf(stderr, "bench-render: %s\n", error.c_str());
    return 1;
  }
  const FanSnapshot full = sample::open_fan(1920, 1080, 12, 8, 120, 5);
  const FanSnapshot worst = sample::open_fan(1920, 1080, 12, 8, 120, sample::kAllBloomed);
  const FanSnapshot plain = sample::open_fan(1920, 1080, 12, 0, 120);
  Overlay overlay;
  overlay.touches = {{1, {900, 500}}, {2, {1100, 620}}};
  overlay.gesture = "drag";
  overlay.fps = 60, overlay.latency_ms = 7.5;

  const Stats a = measure(*r, full, nullptr, frames);
  const Stats b = measure(*r, full, &overlay, frames);
  const Stats c = measure(*r, plain, nullptr, frames);
  const Stats d = measure(*r, worst, nullptr, frames);
  nlohmann::json out{{"size", "1920x1080"},
                     {"frames", frames},
                     {"font", r->font_path()},
                     {"fan_12x8_ms_mean", a.mean_ms}, {"fan_12x8_ms_p50", a.p50_ms}, {"fan_12x8_ms_p99", a.p99_ms},
                     {"fan_12x8_overlay_ms_mean", b.mean_ms},
                     {"fan_12_no_children_ms_mean", c.mean_ms},
                     {"fan_12x8_all_bloomed_ms_mean", d.mean_ms}, {"fan_12x8_all_bloomed_ms_p99", d.p99_ms}};

  if (!sample.empty()) {
    RendererOptions so;
    so.width = 1280, so.height = 800;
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
