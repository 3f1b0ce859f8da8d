// The CPU path's partial repaint (renderer/renderer_cpu.cpp): the canvas keeps
// the frame and a draw paints again only the damage, clipped to it. Unlike
// the GPU's, it is exact: every frame equals a whole repaint byte for byte.
#include <cstring>
#include <vector>

#include <SDL.h>
#include <catch2/catch.hpp>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "renderer/canvas.h"
#include "renderer/draw_list.h"
#include "renderer/fan_painter.h"
#include "renderer/font_path.h"
#include "renderer/renderer.h"
#include "renderer/text.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

// The first row where the two pictures differ, or -1.
int first_different_row(const SDL_Surface* a, const SDL_Surface* b) {
  REQUIRE(a->w == b->w);
  REQUIRE(a->h == b->h);
  for (int y = 0; y < a->h; ++y)
    if (std::memcmp(static_cast<const std::uint8_t*>(a->pixels) + y * a->pitch,
                    static_cast<const std::uint8_t*>(b->pixels) + y * b->pitch, static_cast<std::size_t>(a->w) * 4))
      return y;
  return -1;
}

std::unique_ptr<Renderer> cpu(int w, int h) {
  RendererOptions o;
  o.backend = Backend::cpu;
  o.width = w, o.height = h;
  auto r = Renderer::create(o);
  REQUIRE(r);
  return r;
}

}  // namespace

TEST_CASE("The CPU path repainting only what changed draws every frame of the tour byte for byte as a whole repaint",
          "[repaint]") {
  auto partial = cpu(1280, 800), whole = cpu(1280, 800);
  const Recording rec = read_recording(FANDECK_SOURCE_DIR "/daemon/data/tour.yml");
  const std::vector<TouchFrame> frames = decode_all(rec.device, rec.events);
  Table table(table_options(default_config(), 1280, 800));
  table.advance_to(frames.front().t_us);
  std::int64_t repainted = 0, drawn = 0;
  int compared = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    table.feed(frames[i]);
    if (i % 7 != 0) continue;
    Overlay ov = table.overlay();
    ov.fps = 60, ov.latency_ms = static_cast<float>(i % 5);
    const Overlay* with = i % 3 == 0 ? &ov : nullptr;  // the overlay comes and goes too
    partial->draw(table.snapshot(), with);
    whole->invalidate();  // repainted whole
    whole->draw(table.snapshot(), with);
    REQUIRE(whole->repainted_px() == 1280 * 800);
    repainted += partial->repainted_px(), drawn += 1280 * 800;
    INFO("frame " << i);
    REQUIRE(first_different_row(partial->surface(), whole->surface()) == -1);
    ++compared;
  }
  CHECK(compared > 50);
  CHECK(repainted < drawn / 2);  // most of the tour repaints a part of the screen
}

TEST_CASE("The CPU path repaints nothing for an unchanged frame and only near a leafed blade", "[repaint]") {
  auto r = cpu(1920, 1080);
  FanSnapshot fan = sample::open_fan(1920, 1080, 12, 0, 120);
  r->draw(fan);
  CHECK(r->repainted_px() == 1920 * 1080);
  r->draw(fan);
  CHECK(r->repainted_px() == 0);
  const Rgba far = r->read_pixel(1900, 1060);
  const Rgba before = r->read_pixel(955, 300);  // between blades 5 and 6
  sample::turn(fan.blades[6], fan.blades[6].pivot, -6);  // over that point
  r->draw(fan);
  CHECK(r->repainted_px() > 0);
  CHECK(r->repainted_px() < 1920 * 1080 / 4);
  CHECK_FALSE(r->read_pixel(955, 300) == before);
  CHECK(r->read_pixel(1900, 1060) == far);
  Style other = r->style();
  other.vignette = 0.5f;
  r->style() = other;  // a new style repaints everything
  r->draw(fan);
  CHECK(r->repainted_px() == 1920 * 1080);
}

TEST_CASE("Painting with the canvas clipped changes only pixels inside the clip, as a whole paint does there",
          "[repaint]") {
  auto whole = Canvas::create(800, 600), clipped = Canvas::create(800, 600);
  REQUIRE(whole);
  REQUIRE(clipped);
  TextCache text(find_fonts(""));
  const Style style;
  const FanSnapshot fan = sample::open_fan(800, 600, 12, 8, 120, 5);
  DrawList list;  // points into fan
  list.build(fan, style);
  paint_fan(*whole, text, style, list);
  clipped->clear(0xFF123456u);
  const PixelBox clip{130, 90, 517, 333};
  clipped->set_clip(clip);
  paint_fan(*clipped, text, style, list);
  clipped->clear_clip();
  int inside_differs = 0, outside_touched = 0, inside_blade = 0;
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < 800; ++x) {
      const bool in = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1;
      const std::uint32_t p = clipped->row(y)[x];
      if (in) inside_differs += p != whole->row(y)[x], inside_blade += p != whole->row(0)[0];
      else outside_touched += p != 0xFF123456u;
    }
  CHECK(inside_differs == 0);
  CHECK(outside_touched == 0);
  CHECK(inside_blade > 10000);  // the clip does hold part of the fan
}
