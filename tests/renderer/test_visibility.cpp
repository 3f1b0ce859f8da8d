// Visibility: what later opaque shapes leave of a layer, and when a cut is
// worth its slivers.
#include <catch2/catch.hpp>

#include "renderer/visibility.h"

using namespace fandeck;

namespace {

const ShadeCost kCost{3.7f, 13.8f, 450};  // llvmpipe's, as the GPU painter uses

bool covers(const std::vector<Convex>& pieces, glm::vec2 p) {
  for (const Convex& c : pieces) {
    // Inside a convex polygon: on one side of every edge, whichever way it winds.
    int pos = 0, neg = 0;
    for (int i = 0; i < c.n; ++i) {
      const glm::vec2 a = c.v[i], b = c.v[(i + 1) % c.n];
      const float cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      pos += cross > 0, neg += cross < 0;
    }
    if (c.n >= 3 && (pos == 0 || neg == 0)) return true;
  }
  return false;
}

float area(const std::vector<Convex>& pieces) {
  float sum = 0;
  for (const Convex& c : pieces) sum += c.area();
  return sum;
}

}  // namespace

TEST_CASE("Cutting a shape out of a piece leaves the piece's area less the shape's, outside the shape", "[visibility]") {
  std::vector<Convex> pieces{box_polygon({0, 0}, {100, 100})}, scratch;
  subtract(pieces, box_polygon({10, 20}, {90, 70}), scratch);
  CHECK(area(pieces) == Approx(10000 - 80 * 50));
  CHECK_FALSE(covers(pieces, {50, 45}));
  CHECK(covers(pieces, {5, 5}));
  CHECK(covers(pieces, {95, 95}));
}

TEST_CASE("A cut that would hide a few pixels but leave slivers costing more keeps the piece whole", "[visibility]") {
  // A 2 px strip across a 100 x 10 piece: two pieces, two more edges 10 px
  // long, to hide 20 pixels.
  const Convex strip = box_polygon({50, -5}, {52, 15});
  std::vector<Convex> cut{box_polygon({0, 0}, {100, 10})}, kept = cut, scratch;
  subtract(cut, strip, scratch);
  subtract(kept, strip, scratch, 64, &kCost);
  CHECK(cut.size() == 2);
  REQUIRE(kept.size() == 1);
  CHECK(kept[0].area() == Approx(1000));
  CHECK(kCost.of(kept[0]) < kCost.of(cut[0]) + kCost.of(cut[1]));
}

TEST_CASE("A cut that hides most of a piece is made whatever it costs in edges", "[visibility]") {
  std::vector<Convex> pieces{box_polygon({0, 0}, {100, 100})}, scratch;
  subtract(pieces, box_polygon({5, 5}, {95, 95}), scratch, 64, &kCost);
  CHECK(area(pieces) == Approx(10000 - 90 * 90));
  CHECK_FALSE(covers(pieces, {50, 50}));
}

TEST_CASE("A piece wholly inside the shape goes, one clear of it stays as it is", "[visibility]") {
  std::vector<Convex> pieces{box_polygon({20, 20}, {30, 30}), box_polygon({200, 0}, {210, 10})}, scratch;
  subtract(pieces, box_polygon({0, 0}, {100, 100}), scratch, 64, &kCost);
  REQUIRE(pieces.size() == 1);
  CHECK(pieces[0].lo.x == 200);
  CHECK(pieces[0].area() == Approx(100));
}
