// The GPU path draws the CPU reference's picture, on key frames of the tour.
//
// Tolerance: mean absolute difference at most 1/255 per channel, and at most
// 0.5 % of pixels differing by more than 16 in any channel. The layers are
// painted by the CPU painter itself, so shapes, colours and labels agree; what
// differs is where a layer is resampled: the GPU samples each cached layer
// bilinearly at the blade's angle (a second filter over an antialiased edge or
// a glyph, up to about a quarter of the edge contrast), sizes are cached to a
// quarter pixel, and blending rounds in 8-bit premultiplied steps rather than
// the CPU's straight blend. All of that lies on edges and text.
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <SDL.h>
#include <SDL_image.h>
#include <catch2/catch.hpp>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "tests/renderer/gpu_context.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

struct Difference {
  double mean_abs = 0;     // per channel, in 8-bit steps
  double over_16 = 0;      // fraction of pixels with a channel off by more than 16
  double over_1 = 0;       // fraction of pixels with a channel off by more than 1
  int worst = 0;
  int worst_x = 0, worst_y = 0;  // where
};

Difference compare(const SDL_Surface* a, const SDL_Surface* b) {
  REQUIRE(a->w == b->w);
  REQUIRE(a->h == b->h);
  long long sum = 0, over = 0, over_1 = 0;
  Difference d;
  for (int y = 0; y < a->h; ++y) {
    const auto* pa = reinterpret_cast<const std::uint32_t*>(static_cast<const std::uint8_t*>(a->pixels) + y * a->pitch);
    const auto* pb = reinterpret_cast<const std::uint32_t*>(static_cast<const std::uint8_t*>(b->pixels) + y * b->pitch);
    for (int x = 0; x < a->w; ++x) {
      int m = 0;
      for (int k = 0; k < 24; k += 8) {
        const int e = std::abs(static_cast<int>((pa[x] >> k) & 0xFF) - static_cast<int>((pb[x] >> k) & 0xFF));
        sum += e, m = std::max(m, e);
      }
      if (m > 16) ++over;
      if (m > 1) ++over_1;
      if (m > d.worst) d.worst = m, d.worst_x = x, d.worst_y = y;
    }
  }
  const double n = static_cast<double>(a->w) * a->h;
  d.mean_abs = static_cast<double>(sum) / (3 * n);
  d.over_16 = static_cast<double>(over) / n;
  d.over_1 = static_cast<double>(over_1) / n;
  return d;
}

void check_same(Renderer& cpu, Renderer& gpu, const FanSnapshot& f, const Overlay* ov, const std::string& name,
                double over_16 = 0.005) {
  cpu.draw(f, ov);
  gpu.draw(f, ov);
  const Difference d = compare(cpu.surface(), gpu.surface());
  INFO(name << ": mean " << d.mean_abs << "/255, " << d.over_16 * 100 << " % over 16, worst " << d.worst);
  if (const char* dir = getenv("FANDECK_PICTURE_DIR")) {  // to look at by eye
    cpu.save_png(std::string(dir) + "/" + name + "-cpu.png");
    gpu.save_png(std::string(dir) + "/" + name + "-gpu.png");
  }
  CHECK(d.mean_abs <= 1.0);  // the issue allows 2/255
  CHECK(d.over_16 <= over_16);
}

std::vector<TouchFrame> tour_frames() {
  const Recording rec = read_recording(FANDECK_SOURCE_DIR "/daemon/data/tour.yml");
  return decode_all(rec.device, rec.events);
}

}  // namespace

TEST_CASE("The GPU path draws the CPU's picture on key frames of the tour", "[gpu]") {
  auto gpu = test::gpu_offscreen(1920, 1080);
  if (!gpu) return;
  auto cpu = test::cpu_offscreen(1920, 1080);
  const std::vector<TouchFrame> frames = tour_frames();
  REQUIRE(frames.size() > 100);
  Table table(table_options(default_config(), 1920, 1080));
  table.advance_to(frames.front().t_us);
  // Key frames: closed, opening, a drag, a bloom, the end of the tour.
  const std::size_t keys[] = {0, frames.size() / 5, frames.size() * 2 / 5, frames.size() * 3 / 5,
                              frames.size() * 4 / 5, frames.size() - 1};
  std::size_t next = 0;
  for (std::size_t k : keys) {
    for (; next <= k; ++next) table.feed(frames[next]);
    table.advance_to(frames[k].t_us + 50'000);
    Overlay ov = table.overlay();
    ov.fps = 60, ov.latency_ms = 4.2;
    check_same(*cpu, *gpu, table.snapshot(), nullptr, "tour-" + std::to_string(k));
    if (k == keys[2]) check_same(*cpu, *gpu, table.snapshot(), &ov, "tour-overlay-" + std::to_string(k));
  }
  // A panel turned a quarter: labels read along the output's y (as
  // daemon/rotation.h sets it), on both paths alike.
  cpu->style().reading_right = gpu->style().reading_right = {0, 1};
  check_same(*cpu, *gpu, table.snapshot(), nullptr, "tour-reading-down");
}

// bench-render's worst case: 109 blades, every edge visible, at 4K. Edges
// are the GPU's one source of difference, and here they are over a hundred
// overlapping outlines: measured 0.52 % of pixels over 16 (1.1 % at 1080p,
// where the same edges are twice as dense), so this case allows 0.75 %.
TEST_CASE("The GPU path draws the CPU's picture of a fully bloomed fan at 4K, edges aside", "[gpu]") {
  auto gpu = test::gpu_offscreen(3840, 2160);
  if (!gpu) return;
  auto cpu = test::cpu_offscreen(3840, 2160);
  check_same(*cpu, *gpu, sample::open_fan(3840, 2160, 12, 8, 120, sample::kAllBloomed), nullptr, "bloomed-4k", 0.0075);
}

// The partial repaint (renderer/damage.h) against repainting each frame
// whole, over the tour's frames with the overlay on and off: the same pixels
// within one level (the background's vertex colours interpolate over pieces
// cut differently: a tenth of a level before rounding). Measured: at most
// 3.9e-6 of the pixels (4 in a frame) off by more than one level; allowed:
// 2e-5. With the opaque cores cut a pixel inside the edge instead of 1.5,
// 5.6e-5 were: the layer's bilinear sampling leaves a blade translucent up
// to ~1.1 px inside its edge, and the cut-away pixels below showed the frame
// before through it. What remains is now and then one pinhole pixel, where
// a piece's seams meet in a T-junction and the rasteriser covers neither
// side (frame 23 of the tour has one, 67 levels off).
TEST_CASE("Repainting only what changed gives the picture of repainting every frame whole", "[gpu]") {
  auto partial = test::gpu_offscreen(1280, 800);
  if (!partial) return;
  auto whole = test::gpu_offscreen(1280, 800);
  const std::vector<TouchFrame> frames = tour_frames();
  Table table(table_options(default_config(), 1280, 800));
  table.advance_to(frames.front().t_us);
  std::int64_t repainted = 0, drawn = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    table.feed(frames[i]);
    if (i % 23 != 0) continue;  // a frame now and then: larger changes than at 60 Hz
    Overlay ov = table.overlay();
    ov.fps = 60, ov.latency_ms = static_cast<float>(i % 7);
    const Overlay* with = i % 3 == 0 ? &ov : nullptr;
    partial->draw(table.snapshot(), with);
    whole->invalidate();
    whole->draw(table.snapshot(), with);
    repainted += partial->repainted_px(), drawn += 1280 * 800;
    const Difference d = compare(partial->surface(), whole->surface());
    INFO("frame " << i << ": worst " << d.worst << " at " << d.worst_x << "," << d.worst_y << ", mean " << d.mean_abs);
    REQUIRE(d.over_1 <= 2e-5);
    REQUIRE(d.mean_abs <= 0.2);
  }
  CHECK(repainted < drawn);  // it did repaint less than everything
}

TEST_CASE("An unchanged frame repaints no pixel, and a leafed blade only a part of the screen", "[gpu]") {
  auto gpu = test::gpu_offscreen(1920, 1080);
  if (!gpu) return;
  FanSnapshot fan = sample::open_fan(1920, 1080, 12, 0, 120);
  gpu->draw(fan);
  CHECK(gpu->repainted_px() == 1920 * 1080);
  gpu->draw(fan);
  CHECK(gpu->repainted_px() == 0);
  const Rgba before = gpu->read_pixel(955, 300);  // between blades 5 and 6
  sample::turn(fan.blades[6], fan.blades[6].pivot, -6);  // over that point
  gpu->draw(fan);
  CHECK(gpu->repainted_px() > 0);
  CHECK(gpu->repainted_px() < 1920 * 1080 / 4);
  CHECK_FALSE(gpu->read_pixel(955, 300) == before);  // drawn anew
}
