// Damage: what a frame repaints, from what changed since the frame before.
#include <limits>

#include <catch2/catch.hpp>

#include "renderer/damage.h"

using namespace fandeck;

namespace {

Convex box(float x0, float y0, float x1, float y1) {
  Convex c;
  c.n = 4;
  c.v = {glm::vec2{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  c.finish();
  return c;
}

// A long thin diagonal, as a blade at 45 degrees.
Convex diagonal(glm::vec2 from, float length) {
  Convex c;
  c.n = 4;
  const glm::vec2 a{0.7071f, 0.7071f}, n{-0.7071f * 20, 0.7071f * 20};
  c.v = {from - n, from + a * length - n, from + a * length + n, from + n};
  c.finish();
  return c;
}

void frame(Damage& d, const std::vector<std::pair<std::uint64_t, Convex>>& things, int w = 1920, int h = 1080,
           std::uint64_t scene = 1) {
  d.begin(w, h, scene);
  for (const auto& [print, extent] : things) d.add(print, extent);
  d.finish();
}

bool covered(const Damage& d, glm::vec2 p) {
  for (const Damage::Rect& r : d.rects())
    if (p.x >= r.x0 && p.x < r.x1 && p.y >= r.y0 && p.y < r.y1) return true;
  return false;
}

bool disjoint_and_aligned(const Damage& d) {
  const auto& rs = d.rects();
  for (std::size_t i = 0; i < rs.size(); ++i) {
    if (rs[i].x0 % Damage::kTile || rs[i].y0 % Damage::kTile || rs[i].x0 >= rs[i].x1 || rs[i].y0 >= rs[i].y1)
      return false;
    for (std::size_t j = i + 1; j < rs.size(); ++j)
      if (rs[i].x0 < rs[j].x1 && rs[j].x0 < rs[i].x1 && rs[i].y0 < rs[j].y1 && rs[j].y0 < rs[i].y1) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("The first frame, a new size and a new scene repaint everything", "[damage]") {
  Damage d;
  const std::vector<std::pair<std::uint64_t, Convex>> things = {{1, box(100, 100, 300, 200)}};
  frame(d, things);
  CHECK(d.full());
  CHECK(d.area() == 1920 * 1080);
  frame(d, things, 1280, 800);
  CHECK(d.full());
  CHECK(d.area() == 1280 * 800);
  frame(d, things, 1280, 800, 2);
  CHECK(d.full());
  d.invalidate();
  frame(d, things, 1280, 800, 2);
  CHECK(d.full());
}

TEST_CASE("A frame like the one before repaints nothing", "[damage]") {
  Damage d;
  const std::vector<std::pair<std::uint64_t, Convex>> things = {{1, box(100, 100, 300, 200)},
                                                                {2, diagonal({500, 100}, 600)}};
  frame(d, things);
  frame(d, things);
  CHECK(d.none());
  CHECK(d.area() == 0);
}

TEST_CASE("A moved blade repaints the tiles of its old and new place, and nothing far from them", "[damage]") {
  Damage d;
  frame(d, {{1, box(100, 100, 300, 200)}, {2, diagonal({500, 100}, 600)}, {3, box(1500, 800, 1700, 900)}});
  const Convex moved = diagonal({520, 110}, 600);
  frame(d, {{1, box(100, 100, 300, 200)}, {2, moved}, {3, box(1500, 800, 1700, 900)}});
  REQUIRE_FALSE(d.none());
  CHECK_FALSE(d.full());
  CHECK(disjoint_and_aligned(d));
  for (int i = 0; i < 4; ++i) {
    CHECK(covered(d, moved.v[i]));
    CHECK(covered(d, diagonal({500, 100}, 600).v[i]));
  }
  CHECK(covered(d, {800, 400}));        // the middle of the blade
  CHECK_FALSE(covered(d, {200, 150}));  // the still box
  CHECK_FALSE(covered(d, {1600, 850}));
  CHECK_FALSE(covered(d, {900, 150}));  // inside the blade's bounding box, far from the blade
  CHECK(d.area() < 1920 * 1080 / 5);
}

TEST_CASE("Things that change places in the draw order repaint both places", "[damage]") {
  Damage d;
  frame(d, {{1, box(100, 100, 300, 200)}, {2, box(1000, 500, 1200, 600)}});
  frame(d, {{2, box(1000, 500, 1200, 600)}, {1, box(100, 100, 300, 200)}});
  CHECK(covered(d, {200, 150}));
  CHECK(covered(d, {1100, 550}));
  CHECK_FALSE(covered(d, {600, 900}));
}

TEST_CASE("A thing that comes or goes repaints where it is or was", "[damage]") {
  Damage d;
  frame(d, {{1, box(100, 100, 300, 200)}});
  frame(d, {{1, box(100, 100, 300, 200)}, {7, box(1000, 500, 1200, 600)}});
  CHECK(covered(d, {1100, 550}));
  CHECK_FALSE(covered(d, {200, 150}));
  frame(d, {{1, box(100, 100, 300, 200)}});
  CHECK(covered(d, {1100, 550}));
  CHECK_FALSE(covered(d, {200, 150}));
}

TEST_CASE("A thing that is not finite damages nothing, and one larger than the screen damages all of it",
          "[damage]") {
  Damage d;
  frame(d, {{1, box(100, 100, 300, 200)}});
  Convex nan = box(0, 0, 10, 10);
  nan.v[1].x = nan.lo.x = std::numeric_limits<float>::quiet_NaN();
  frame(d, {{1, box(100, 100, 300, 200)}, {3, nan}});
  CHECK(d.none());
  frame(d, {{1, box(100, 100, 300, 200)}, {2, box(-5000, -5000, 9000, 9000)}});
  CHECK(d.full());
  CHECK(d.area() == 1920 * 1080);
}

TEST_CASE("Clipping to the damage keeps a polygon inside one rectangle whole and cuts one across its edge",
          "[damage]") {
  Damage d;
  frame(d, {{1, box(100, 100, 120, 120)}});
  frame(d, {{1, box(110, 100, 130, 120)}});  // damage: the tiles x 64..192, y 64..128
  REQUIRE(d.rects().size() == 1);
  CHECK(d.rects()[0].x0 == 64);
  CHECK(d.rects()[0].x1 == 192);
  CHECK(d.rects()[0].y0 == 64);
  CHECK(d.rects()[0].y1 == 128);
  std::vector<Convex> out;
  d.clip(box(70, 70, 150, 120), out);
  REQUIRE(out.size() == 1);
  CHECK(out[0].lo.x == 70);
  CHECK(out[0].hi.x == 150);
  out.clear();
  d.clip(box(0, 100, 400, 110), out);
  REQUIRE(out.size() == 1);
  CHECK(out[0].lo.x == d.rects()[0].x0);
  CHECK(out[0].hi.x == d.rects()[0].x1);
  out.clear();
  d.clip(box(1000, 1000, 1100, 1050), out);
  CHECK(out.empty());
}
