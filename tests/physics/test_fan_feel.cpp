// The feel of the fan's flights, through the intent API: how the grid slider
// shapes a flight into the grid (scene 5: weak is bouncy, strong comes
// straight in), and how soon a tap's open, close or bloom is at rest while
// its blades still trail and swing past their slots (the flutter).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tests/physics/fan_table.h"

using namespace fandeck;
using namespace fandeck::fan_test;

namespace {

constexpr double kSettleS = 1.2;  // issue 10: at rest within this, flutter and all

// Steps until the fan rests (at least 0.1 s: an intent shows once stepped);
// the fan's own seconds it took, or `limit` if it never did.
template <class Each>
double settle(Table& tb, double limit, Each each) {
  const std::int64_t start = tb.t;
  while ((tb.t - start < 100'000 || !tb.fan.at_rest()) && tb.t - start < static_cast<std::int64_t>(limit * 1e6)) {
    tb.t += kStep;
    tb.fan.advance_to(tb.t);
    each();
  }
  return static_cast<double>(tb.t - start) / 1e6;
}
double settle(Table& tb, double limit = 6) {
  return settle(tb, limit, [] {});
}

glm::vec2 centre(const Table& tb, int i) { return tb.on({Part::Kind::blade, i}, 0.5f); }

struct GridFlight {
  float overshoot_px = 0;  // the furthest any blade's centre went past its cell, along its flight
  double settle_s = 0;
};

// Turns the grid on and follows every blade's centre until the fan rests.
GridFlight fly_to_grid(Table& tb) {
  const int n = tb.fan.blade_count();
  std::vector<glm::vec2> start(n);
  std::vector<std::vector<glm::vec2>> track(n);
  for (int i = 0; i < n; ++i) start[i] = centre(tb, i);
  REQUIRE(tb.fan.set_grid(true, tb.t));
  GridFlight f;
  f.settle_s = settle(tb, 8, [&] {
    for (int i = 0; i < n; ++i) track[i].push_back(centre(tb, i));
  });
  for (int i = 0; i < n; ++i) {
    const glm::vec2 end = centre(tb, i), way = end - start[i];
    if (glm::length(way) < 1) continue;
    for (glm::vec2 q : track[i]) f.overshoot_px = std::max(f.overshoot_px, glm::dot(q - end, glm::normalize(way)));
  }
  return f;
}

// A fresh fan on a 1280x800 screen, settled into its layout.
void settle_in(Table& tb) {
  tb.fan.resize(1280, 800, tb.t);
  tb.run(0.5);
  settle(tb);
}

// Blade i's angle from the cover, degrees.
float from_cover(const Table& tb, int i) {
  return to_deg(wrapped_difference(tb.fan.angle({Part::Kind::blade, i}), tb.fan.angle({Part::Kind::cover})));
}

}  // namespace

TEST_CASE("a strong grid flies every blade straight into its cell; a weak one overshoots, swings back and settles",
          "[fan][grid][feel]") {
  FanParams strong, weak;
  strong.grid_strength = 0.95f, weak.grid_strength = 0.3f;
  Table s(strong), w(weak);
  settle_in(s), settle_in(w);
  const GridFlight jerky = fly_to_grid(s), bouncy = fly_to_grid(w);
  INFO("overshoot strong " << jerky.overshoot_px << " px, weak " << bouncy.overshoot_px << " px");
  CHECK(jerky.overshoot_px < 1);  // the family's sub-blades no longer ride on the blade's pull (25 px)
  CHECK(bouncy.overshoot_px > 20);
  // Both come to rest, each blade in its cell, level (labels read left to right).
  CHECK(jerky.settle_s < 2);
  CHECK(bouncy.settle_s < 2);
  for (Table* tb : {&s, &w})
    for (int i = 0; i < tb->fan.blade_count(); ++i) CHECK(std::fabs(tb->fan.angle({Part::Kind::blade, i})) < 0.01f);
}

TEST_CASE("a blade re-oriented to point away from its grid cell turns round on its way there, without stalling",
          "[fan][grid][feel]") {
  Table tb;
  settle_in(tb);
  REQUIRE(tb.fan.reorient(2, tb.t));
  settle(tb);
  REQUIRE(std::cos(tb.fan.angle({Part::Kind::blade, 2})) < -0.99f);  // level, pointing left; its cell's points right
  const GridFlight f = fly_to_grid(tb);
  // Pulled by its ends alone it slid there as a stuck rod for a second and
  // then flipped through its cell (3.1 s to rest).
  CHECK(f.settle_s <= kSettleS);
  CHECK(std::fabs(tb.fan.angle({Part::Kind::blade, 2})) < 0.01f);
}

TEST_CASE("a tap closes the fan and it is at rest within 1.2 s, every blade stacked on the cover", "[fan][feel]") {
  Table tb;
  settle_in(tb);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  CHECK(settle(tb) <= kSettleS);  // the open state crept toward 0 for 1.5 s
  CHECK(tb.fan.open() == 0);
  for (int i = 0; i < tb.fan.blade_count(); ++i) CHECK(std::fabs(from_cover(tb, i)) < 1);
}

TEST_CASE("a tap opens the closed fan, its last blade swings past its slot and back, at rest within 1.2 s",
          "[fan][feel]") {
  Table tb;
  settle_in(tb);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  settle(tb);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  const int last = tb.fan.blade_count() - 1;
  float furthest = 0;
  CHECK(settle(tb, 6, [&] { furthest = std::max(furthest, from_cover(tb, last)); }) <= kSettleS);
  CHECK(tb.fan.open() == 1);
  const float slot = tb.fan.params().open_deg * static_cast<float>(last + 1);
  CHECK(from_cover(tb, last) == Approx(slot).margin(1));
  CHECK(furthest > slot + 2);  // the flutter: it trails, then swings on past
}

TEST_CASE("a tapped blade blooms its sub-blades to their slots and is at rest within 1.2 s; folded, as soon",
          "[fan][feel]") {
  Table tb;
  settle_in(tb);
  const Part five{Part::Kind::blade, 5};
  tb.fan.tap(five, tb.t);
  CHECK(settle(tb) <= kSettleS);
  const FanParams& p = tb.fan.params();
  for (int j = 0; j < 8; ++j) {
    const float at = to_deg(wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 5, j}), tb.fan.angle(five)));
    CHECK(at == Approx(p.sub_first_deg + p.sub_open_deg * static_cast<float>(j)).margin(0.5));
  }
  tb.fan.tap(five, tb.t);
  CHECK(settle(tb) <= kSettleS);
  for (int j = 0; j < 8; ++j)  // folded on their blade
    CHECK(std::fabs(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 5, j}), tb.fan.angle(five)))) < 1);
}
