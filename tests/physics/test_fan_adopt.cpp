// A reloaded fan takes over the running one (physics/fan_adopt.cpp): kept
// blades stay where they are by label, new ones lay in, removed ones fly
// out, a new geometry is flown to without a jump.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "tests/physics/fan_angles.h"
#include "physics/angle.h"
#include "physics/fan.h"
#include "tests/physics/fan_table.h"

using namespace fandeck;
using namespace fandeck::fan_test;

namespace {

// The running fan a visitor left: blade 5 leafed 4 degrees on, blade 3
// bloomed, the fan locked, all at rest.
void visited(Table& tb) {
  tb.run(1);
  const glm::vec2 c = tb.ring();
  const float a0 = tb.fan.angle({Part::Kind::blade, 5});
  tb.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, 270, a0 + deg(4) * u); }, 0.3);
  tb.fan.tap({Part::Kind::blade, 3}, tb.t);
  tb.run(1);
  REQUIRE(tb.fan.set_lock(true, tb.t));
  for (int k = 0; k < 100 && !tb.fan.at_rest(); ++k) tb.run(0.1);
  REQUIRE(tb.fan.at_rest());
}

using test::angles;
using test::worst_turn;

int index_of(const Fan& f, const std::string& label) {
  const FanSnapshot s = f.snapshot();
  for (const BladeSnapshot& b : s.blades)
    if (b.label == label) return b.id;
  return -1;
}

// At least half a second (right after an intent nothing has moved yet: at rest), then until at rest.
void settle(Fan& f, std::int64_t& t) {
  for (int k = 0; k < 100 && (k < 5 || !f.at_rest()); ++k) f.advance_to(t += 100'000);
}

}  // namespace

TEST_CASE("a reloaded fan with one blade added keeps the others' angles, open, lock and bloom, and lays the new one in", "[fan][reload]") {
  Table tb;
  visited(tb);
  const FanSnapshot before = tb.fan.snapshot();
  Catalogue more = demo_catalogue();
  more.categories.insert(more.categories.begin() + 7, Category{"Teal", {0, 128, 128}, {{"Lagoon", {0, 110, 110}}}});
  Fan f(tb.fan, more, {});
  const FanSnapshot first = f.snapshot();
  CHECK(worst_turn(angles(before), angles(first)) < 0.01f);  // the first frame looks the same
  CHECK(first.cover.pivot == before.cover.pivot);
  CHECK(first.open == before.open);
  CHECK(first.locked);
  CHECK(f.expanded(index_of(f, before.blades[3].label)));
  CHECK_FALSE(f.attached(7));  // the new one is on its way in
  std::int64_t t = 0;
  settle(f, t);
  REQUIRE(f.at_rest());
  const FanSnapshot after = f.snapshot();
  CHECK(worst_turn(angles(before), angles(after)) < 0.5f);
  CHECK(after.locked);
  CHECK(after.open == Approx(1.0f));
  CHECK(f.expanded(index_of(f, before.blades[3].label)));
  // In between its neighbours, seated on the ring.
  CHECK(f.attached(7));
  const float lo = after.blades[6].angle_deg, mid = after.blades[7].angle_deg, hi = after.blades[8].angle_deg;
  CHECK(std::remainder(mid - lo, 360.0f) > 5.0f);
  CHECK(std::remainder(hi - mid, 360.0f) > 5.0f);
  CHECK(glm::length(after.blades[7].pivot - after.cover.pivot) < 1.0f);
}

TEST_CASE("a reloaded fan with one blade removed flies it off the screen and keeps the others as they were", "[fan][reload]") {
  Table tb;
  visited(tb);
  const FanSnapshot before = tb.fan.snapshot();
  Catalogue fewer = demo_catalogue();
  const std::string gone = fewer.categories[9].label;
  fewer.categories.erase(fewer.categories.begin() + 9);
  Fan f(tb.fan, fewer, {});
  const FanSnapshot first = f.snapshot();
  CHECK(worst_turn(angles(before), angles(first)) < 0.01f);
  REQUIRE(first.leaving.size() == 1);  // still drawn where it was, on its way out
  CHECK(first.leaving[0].label == gone);
  CHECK(glm::length(first.leaving[0].tip - before.blades[9].tip) < 0.01f);
  CHECK_FALSE(f.at_rest());
  std::int64_t t = 0;
  f.advance_to(t = 300'000);  // halfway: on its way, further out than it was
  REQUIRE(f.snapshot().leaving.size() == 1);
  CHECK(glm::length(f.snapshot().leaving[0].pivot - before.blades[9].pivot) > 300);
  settle(f, t);
  REQUIRE(f.at_rest());
  const FanSnapshot after = f.snapshot();
  CHECK(after.leaving.empty());  // gone
  CHECK(after.blades.size() == 11);
  CHECK(worst_turn(angles(before), angles(after)) < 0.5f);
  CHECK(after.locked);
  CHECK(f.expanded(index_of(f, before.blades[3].label)));
}

TEST_CASE("a reloaded fan in the grid stays in the grid, each kept blade where it lay", "[fan][reload]") {
  Table tb;
  tb.fan.resize(1600, 1000, tb.t);
  REQUIRE(tb.fan.set_grid(true, tb.t));
  tb.run(3);
  const FanSnapshot before = tb.fan.snapshot();
  Catalogue fewer = demo_catalogue();
  fewer.categories.erase(fewer.categories.begin());
  Fan f(tb.fan, fewer, {});
  CHECK(f.grid());
  const FanSnapshot first = f.snapshot();
  for (int i = 0; i < 11; ++i) CHECK(glm::length(first.blades[i].pivot - before.blades[i + 1].pivot) < 0.01f);
  std::int64_t t = 0;
  settle(f, t);
  CHECK(f.grid());
  CHECK(f.snapshot().leaving.empty());
  // Grid off: back into the fan as they were before it.
  REQUIRE(f.set_grid(false, t));
  settle(f, t);
  for (int i = 0; i < 11; ++i) CHECK(f.attached(i));
}

TEST_CASE("a reload that moves the ring and lengthens the blades flies the fan there without a jump", "[fan][reload]") {
  Table tb;
  visited(tb);
  const FanSnapshot before = tb.fan.snapshot();
  FanParams bigger;
  bigger.ring += glm::vec2{120, -60};
  bigger.blade_length = 360, bigger.sub_length = 200;
  Fan f(tb.fan, demo_catalogue(), bigger);
  // Every drawn point, frame by frame at 60 Hz: none moves far in a frame.
  auto points = [](const FanSnapshot& s) {
    std::vector<glm::vec2> p{s.cover.pivot, s.cover.tip};
    for (const BladeSnapshot& b : s.blades) {
      p.push_back(b.pivot), p.push_back(b.tip);
      for (const BladeSnapshot& c : b.children) p.push_back(c.pivot), p.push_back(c.tip);
    }
    return p;
  };
  std::vector<glm::vec2> last = points(f.snapshot());
  CHECK(glm::length(last[1] - before.cover.tip) < 0.01f);  // the first frame as before
  float worst = 0;
  std::int64_t t = 0;
  for (int k = 1; k <= 180; ++k) {
    f.advance_to(t = k * 1'000'000 / 60);
    const std::vector<glm::vec2> now = points(f.snapshot());
    for (std::size_t i = 0; i < now.size(); ++i) worst = std::max(worst, glm::length(now[i] - last[i]));
    last = now;
  }
  CHECK(worst < 12.0f);  // the move is 134 px, the tips' 190 px: a jump would be that in one frame
  settle(f, t);
  REQUIRE(f.at_rest());
  const FanSnapshot after = f.snapshot();
  CHECK(glm::length(after.cover.pivot - (before.cover.pivot + glm::vec2{120, -60})) < 1.0f);
  CHECK(glm::length(after.cover.tip - after.cover.pivot) == Approx(360).margin(1));
  CHECK(glm::length(after.blades[4].tip - after.blades[4].pivot) == Approx(360).margin(1));
  // The blades keep their angles from the cover.
  for (std::size_t i = 0; i < after.blades.size(); ++i)
    CHECK(std::abs(std::remainder((after.blades[i].angle_deg - after.cover.angle_deg) -
                                      (before.blades[i].angle_deg - before.cover.angle_deg), 360.0f)) < 0.5f);
  CHECK(after.locked);
}

TEST_CASE("a reload into scene 0 ends the grid and the lock, and keeps the blades", "[fan][reload]") {
  Table tb;
  visited(tb);
  FanParams natural;
  natural.magic = false;
  Fan f(tb.fan, demo_catalogue(), natural);
  CHECK_FALSE(f.magic());
  CHECK_FALSE(f.locked());
  CHECK_FALSE(f.params().magic);
  CHECK(worst_turn(angles(tb.fan.snapshot()), angles(f.snapshot())) < 0.01f);
}

TEST_CASE("a second reload before the first has landed flies on to the same layout, and what was leaving still leaves", "[fan][reload]") {
  Table tb;
  visited(tb);
  const FanSnapshot before = tb.fan.snapshot();
  FanParams moved;
  moved.ring += glm::vec2{150, 0};
  Catalogue fewer = demo_catalogue();
  fewer.categories.pop_back();
  Fan f(tb.fan, fewer, moved);
  f.advance_to(300'000);  // on the way
  REQUIRE(f.snapshot().leaving.size() == 1);
  const glm::vec2 mid = f.snapshot().cover.pivot;
  CHECK(glm::length(mid - before.cover.pivot) > 10);
  Fan g(f, fewer, moved);
  CHECK(g.snapshot().cover.pivot == mid);
  REQUIRE(g.snapshot().leaving.size() == 1);
  CHECK(glm::length(g.snapshot().leaving[0].tip - f.snapshot().leaving[0].tip) < 0.01f);
  std::int64_t t = 0;
  settle(g, t);
  REQUIRE(g.at_rest());
  CHECK(glm::length(g.snapshot().cover.pivot - (before.cover.pivot + glm::vec2{150, 0})) < 1.0f);
  CHECK(g.snapshot().leaving.empty());
  CHECK(worst_turn(angles(before), angles(g.snapshot())) < 0.5f);
}

TEST_CASE("a reload keeps a torn-off blade loose where it lies, and lays a new blade into the grid's cells", "[fan][reload]") {
  Table tb;
  tb.fan.resize(1600, 1000, tb.t);
  tb.run(1);
  REQUIRE(tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t));
  const glm::vec2 g = tb.on({Part::Kind::blade, 6}, 0.9f), out = glm::normalize(g - tb.ring());
  tb.drag(1, {Part::Kind::blade, 6}, [&](float u) { return g + 300 * u * out; }, 0.4);
  tb.fan.finger_end(9, tb.on({Part::Kind::cover}, 0.5f), {0, 0}, tb.t);
  tb.run(2);
  REQUIRE_FALSE(tb.fan.attached(6));
  const glm::vec2 lies = tb.fan.snapshot().blades[6].pivot;
  Catalogue more = demo_catalogue();
  more.categories.push_back(Category{"Teal", {0, 128, 128}, {}});
  Fan f(tb.fan, more, {});
  CHECK_FALSE(f.attached(6));
  CHECK(f.snapshot().blades[6].pivot == lies);
  std::int64_t t = 0;
  settle(f, t);
  CHECK_FALSE(f.attached(6));
  CHECK(glm::length(f.snapshot().blades[6].pivot - lies) < 1.0f);
  CHECK(f.attached(12));  // the new one, laid in after the last
  // In the grid, a new blade flies from the cover to a cell of its own.
  REQUIRE(f.set_grid(true, t));
  settle(f, t);
  more.categories.push_back(Category{"Olive", {128, 128, 0}, {}});
  Fan h(f, more, {});
  const glm::vec2 cover = h.snapshot().cover.pivot;
  settle(h, t);
  REQUIRE(h.at_rest());
  const FanSnapshot s = h.snapshot();
  CHECK(h.grid());
  CHECK(glm::length(s.blades[13].pivot - cover) > 100);
  for (int i = 0; i < 13; ++i) CHECK(glm::length(s.blades[13].pivot - s.blades[i].pivot) > 30);
}
