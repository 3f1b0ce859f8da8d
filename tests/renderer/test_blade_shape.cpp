#include <cmath>

#include <catch2/catch.hpp>

#include "renderer/blade_shape.h"
#include "renderer/draw_list.h"
#include "renderer/style.h"
#include "tests/renderer/sample_fan.h"

using namespace fandeck;

namespace {

BladeShape horizontal(float width = 40) {
  // Pivot (100, 100), tip (400, 100), tip width 40, pivot width 0.34 * 40.
  return *BladeShape::from(sample::blade(0, "", {1, 2, 3}, {100, 100}, 0, 300, width), 0.34f);
}

}  // namespace

TEST_CASE("blade outline: tip width, pivot width, taper and ends") {
  const BladeShape s = horizontal();
  // Across the tip (just inside the flat end, away from its rounded corners).
  CHECK(s.distance({399, 100}) == Approx(-1).margin(1e-3));
  // Full width where the tip's rounded corners begin (radius 6.8 before the tip).
  CHECK(s.distance({400 - 6.8f, 80}) == Approx(0).margin(0.01));
  CHECK(s.distance({400 - 6.8f, 120}) == Approx(0).margin(0.01));
  // The pivot end is round with radius 0.34 * 20 = 6.8.
  CHECK(s.distance({100 - 6.8f, 100}) == Approx(0).margin(1e-3));
  CHECK(s.distance({100, 100 + 6.8f}) == Approx(0).margin(0.02));
  // Tapered: narrower half way than at the tip.
  CHECK(s.width_at(150) < s.width_at(290));
  CHECK(s.distance({250, 100 + s.width_at(150) / 2}) == Approx(0).margin(0.01));
  // The tip corners are rounded: the box corner itself is outside.
  CHECK(s.distance({400, 120}) > 1.0f);
  // Far away: Euclidean distance to the outline.
  CHECK(s.distance({500, 100}) == Approx(100).margin(1e-3));
}

TEST_CASE("blade outline: row spans hold every pixel near the outline, the core only deep ones") {
  for (float angle : {0.0f, 33.0f, 90.0f, 151.0f, 200.0f, -75.0f}) {
    const BladeShape s =
        *BladeShape::from(sample::blade(0, "", {1, 2, 3}, {300, 300}, angle, 220, 50), 0.34f);
    for (int y = 0; y < 600; ++y) {
      const Span sp = s.span(y, 1.0f, 600);
      const Span core = s.core(y, 2.0f, 600);
      for (int x = 0; x < 600; ++x) {
        const float d = s.distance({x + 0.5f, y + 0.5f});
        const bool in_span = x >= sp.x0 && x <= sp.x1;
        const bool in_core = x >= core.x0 && x <= core.x1;
        if (d < 1.0f && !in_span) FAIL("pixel within reach outside its span at angle " << angle);
        if (in_core && d > -2.0f) FAIL("core pixel not deep inside at angle " << angle);
      }
    }
  }
}

TEST_CASE("blade outline: unusable blades are rejected, degenerate ones do not crash") {
  BladeSnapshot b = sample::blade(0, "", {1, 2, 3}, {100, 100}, 0, 300, 40);
  b.width_px = 0;
  CHECK_FALSE(BladeShape::from(b, 0.34f));
  b.width_px = 40;
  b.tip.x = std::nanf("");
  CHECK_FALSE(BladeShape::from(b, 0.34f));
  b.tip = b.pivot;  // zero length: falls back to the angle, a round dot
  const auto s = BladeShape::from(b, 0.34f);
  REQUIRE(s);
  CHECK(s->distance(b.pivot) < 0);
  b.pivot = {1e9f, 1e9f};
  CHECK_FALSE(BladeShape::from(b, 0.34f));
}

TEST_CASE("blade outline: a collapsed sub-blade is covered by its parent, a bloomed one is not") {
  const BladeShape parent = horizontal(60);
  const BladeShape collapsed =
      *BladeShape::from(sample::blade(1, "", {1, 2, 3}, {100, 100}, 0, 270, 46), 0.34f);
  const BladeShape bloomed =
      *BladeShape::from(sample::blade(1, "", {1, 2, 3}, {100, 100}, 12, 270, 46), 0.34f);
  CHECK(parent.covers(collapsed, 1.0f));
  CHECK_FALSE(parent.covers(bloomed, 1.0f));
}

TEST_CASE("draw list: a blade a reload removed is drawn on top of the fan while it flies out, without a rivet") {
  FanSnapshot fan;
  fan.cover = sample::blade(-1, "Deck", {250, 248, 240}, {300, 300}, 180, 300, 60);
  fan.blades.push_back(sample::blade(0, "Kept", {1, 2, 3}, {300, 300}, -60, 300, 60));
  fan.order = {0, -1};
  fan.leaving.push_back(sample::blade(1, "Gone", {4, 5, 6}, {320, 280}, -30, 300, 60));
  fan.leaving.back().attached = false;
  DrawList list;
  list.build(fan, Style{});
  REQUIRE(list.items().size() == 3);
  CHECK(list.items().back().blade->label == "Gone");
  CHECK(list.rivets().size() == 1);  // the kept blade's, on the ring
}
