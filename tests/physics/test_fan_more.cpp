// Scenario tests of the fan deck, continued (test_fan.cpp has scenes 1-9):
// scene 0 and magic switched at run time, determinism, bad input, and a
// big fan's cover turned with a jump.
#include <catch2/catch.hpp>

#include <random>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"
#include "tests/physics/fan_table.h"

using namespace fandeck;
using namespace fandeck::fan_test;

TEST_CASE("fan 10: scene 0 has natural constraints only", "[fan]") {
  FanParams natural;
  natural.magic = false;
  Table tb(natural), magic;
  CHECK_FALSE(tb.fan.set_lock(true, tb.t));
  CHECK_FALSE(tb.fan.reorient(3, tb.t));
  CHECK_FALSE(tb.fan.set_grid(true, tb.t));
  // No detach, however hard the pull.
  REQUIRE(tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t));
  const glm::vec2 g = tb.on({Part::Kind::blade, 6}, 0.9f), out = glm::normalize(g - tb.ring());
  tb.drag(1, {Part::Kind::blade, 6}, [&](float u) { return g + 400 * u * out; }, 0.4);
  tb.run(1);
  CHECK(tb.fan.attached(6));
  // A natural grip lags the finger; the super-strength grip does not.
  auto leaf = [](Table& t) {
    const glm::vec2 c = t.ring();
    const float a0 = t.fan.angle({Part::Kind::blade, 5});
    const float r = 270, speed = 500;
    return t.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, r, a0 + u * speed * 0.2f / r); }, 0.2);
  };
  Table n2(natural);
  const float lag_natural = leaf(n2), lag_magic = leaf(magic);
  CHECK(lag_magic <= 1.0f);
  CHECK(lag_natural > 2.0f);
}

TEST_CASE("fan: replaying the same events in any chunks gives bit-identical state", "[fan][determinism]") {
  auto replay = [](std::int64_t chunk) {
    Fan f;
    std::int64_t t = 0;
    auto go = [&](std::int64_t until) {
      while (t < until) f.advance_to(t = std::min(until, t + chunk));
    };
    const glm::vec2 c = f.world().x(f.particles({Part::Kind::cover})[0]);
    go(100000);
    f.finger_begin(1, {Part::Kind::blade, 3}, c + 270.0f * unit_at(f.angle({Part::Kind::blade, 3})), t);
    for (int k = 0; k < 50; ++k) {
      go(t + 7000);
      f.finger_move(1, c + 270.0f * unit_at(deg(-120) + deg(0.5f) * k), t);
    }
    f.finger_end(1, c + 270.0f * unit_at(deg(-95)), {300, -200}, t);
    go(t + 50000);
    f.tap({Part::Kind::cover}, t);
    go(t + 300000);
    f.set_grid(true, t);
    go(t + 400000);
    f.resize(600, 800, t);
    go(t + 800000);
    std::uint64_t h = f.world().hash();
    return h;
  };
  const std::uint64_t a = replay(1000000);
  CHECK(replay(1) == a);
  CHECK(replay(3333) == a);
  CHECK(replay(16667) == a);
}

TEST_CASE("fan: bad input never crashes or poisons the fan", "[fan][safety]") {
  Table tb;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::blade, 99}, {10, 10}, tb.t));
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::sub_blade, 2, 42}, {10, 10}, tb.t));
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::cover}, {nan, 0}, tb.t));
  tb.fan.finger_move(77, {1, 1}, tb.t);
  tb.fan.finger_end(77, {1, 1}, {nan, nan}, tb.t);
  tb.fan.tap({Part::Kind::blade, -5}, tb.t);
  CHECK_FALSE(tb.fan.reorient(400, tb.t));
  tb.fan.resize(-1, nan, tb.t);
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 1}, tb.on({Part::Kind::blade, 1}, 0.9f), tb.t));
  tb.fan.finger_move(1, {1e30f, -1e30f}, tb.t + 10000);
  tb.fan.finger_end(1, {0, 0}, {1e30f, nan}, tb.t + 20000);
  tb.fan.advance_to(tb.t - 500000);            // backwards: ignored
  tb.fan.advance_to(std::int64_t(1) << 62);    // absurd: skipped, not spun
  CHECK(tb.fan.world().all_finite());
  CHECK(tb.fan.hit_test({nan, nan}).kind == Part::Kind::none);
}

TEST_CASE("fan 11: magic switched off at run time: blades pass each other, taps do nothing", "[fan]") {
  Table tb;
  REQUIRE(tb.fan.set_magic(false, tb.t));
  CHECK_FALSE(tb.fan.magic());
  CHECK_FALSE(tb.fan.set_lock(true, tb.t));
  tb.fan.tap({Part::Kind::cover}, tb.t);  // no spring-loaded close
  tb.run(1);
  CHECK(tb.fan.open() == 1);
  // Leaf blade 5 through blade 6: nothing stops it.
  const glm::vec2 c = tb.ring();
  const float a5 = tb.fan.angle({Part::Kind::blade, 5});
  tb.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, 270, a5 + deg(20) * u); }, 1.0);
  tb.run(1);
  CHECK(tb.rel(6) < deg(-2));  // blade 6 is now behind blade 5
  REQUIRE(tb.fan.set_magic(true, tb.t));
  CHECK(tb.fan.magic());
  CHECK(tb.fan.set_lock(true, tb.t));
}

// The daemon's fan on a 1920x1080 screen, its cover turned away from the
// closed stack as a finger does it through the gesture binding: gripped
// where it landed, then (once the touch is a drag) a jump of the drag's
// slop, here 3 degrees, in one frame; and once smoothly.
TEST_CASE("fan 4b: a big closed fan opens when its cover is turned away, even with a jump, its rivet nearly still", "[fan]") {
  for (float jump : {0.0f, 3.0f}) {
    FanParams p;
    p.ring = {960, 918};
    p.blade_length = 421.2f, p.blade_width = 84.24f, p.sub_length = 238.7f, p.sub_width = 56.2f;
    Table tb(p);
    tb.fan.tap({Part::Kind::cover}, tb.t);
    tb.run(1.5);
    REQUIRE(tb.fan.open() < 0.01f);
    const glm::vec2 c = tb.ring();
    const float a0 = tb.fan.angle({Part::Kind::cover});
    auto at = [&](float turn_deg) { return around(c, 0.8f * p.blade_length, a0 - deg(turn_deg)); };
    REQUIRE(tb.fan.finger_begin(1, {Part::Kind::cover}, at(0), tb.t));
    float worst = 0, swing = 0;
    for (int k = 0; k <= 110; ++k) {
      const float turn = jump + 0.15f * static_cast<float>(k);
      tb.fan.finger_move(1, at(turn), tb.t += 8000);
      worst = std::max(worst, glm::length(tb.ring() - c));
      swing = std::max(swing, std::fabs(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::cover}), a0 - deg(turn)))));
    }
    tb.fan.finger_end(1, at(jump + 0.15f * 110), {0, 0}, tb.t);
    tb.run(1.5);
    INFO("jump " << jump << " deg: rivet moved up to " << worst << " px, cover off the finger by up to " << swing << " deg");
    CHECK(tb.fan.open() > 0.98f);         // past half way: it drifted open
    CHECK(worst < 0.1f * p.blade_length);  // the rivet does not wander (it flew off the screen)
    CHECK(swing < 6);                      // the cover follows the finger, no wild swing
  }
}

namespace {
// The fastest particle over `seconds` of fan time, px/s.
float fastest_over(Table& tb, double seconds) {
  float v = 0;
  for (std::int64_t end = tb.t + static_cast<std::int64_t>(seconds * 1e6); tb.t < end;) {
    tb.fan.advance_to(tb.t += kStep);
    for (int i = 0; i < tb.fan.world().particle_count(); ++i) v = std::max(v, glm::length(tb.fan.world().velocity(i)));
  }
  return v;
}
}  // namespace

// bench-soak --seed 6: a visitor closed the fan while it stood in the grid,
// then left the grid. The blades flew home to their open places and landed
// in a closed fan, whose spacing holds neighbours within half a degree: the
// rigid ordering swung 150 degrees of fan shut in one sweep, and every
// particle flew at the engine's speed cap. They now fly to the closed stack.
TEST_CASE("a fan closed in the grid comes home closed, and nothing flies apart", "[fan]") {
  Table tb;
  tb.run(1);
  REQUIRE(tb.fan.set_grid(true, tb.t));
  tb.run(2);
  tb.fan.tap({Part::Kind::cover}, tb.t);  // close, in the grid
  tb.run(2);
  REQUIRE(tb.fan.open() == 0);
  REQUIRE(tb.fan.set_grid(false, tb.t));
  CHECK(fastest_over(tb, 3) < 12000);  // a plain flight home peaks at ~8 200 px/s; this one hit the 20 000 cap
  for (int i = 0; i < tb.fan.blade_count(); ++i) CHECK(std::fabs(to_deg(tb.rel(i))) < 2);
}

// bench-soak --seed 6 too: a category bloomed in the grid, then the grid
// left. Its sub-blades were flown to their folded places while their slots
// held them bloomed; the flights' deadline won at the end, 150 px a sweep.
TEST_CASE("a family bloomed in the grid comes home bloomed on its blade, and nothing flies apart", "[fan]") {
  Table tb;
  tb.run(1);
  REQUIRE(tb.fan.set_grid(true, tb.t));
  tb.run(2);
  tb.fan.tap({Part::Kind::blade, 6}, tb.t);  // bloom, in the grid
  tb.run(2);
  REQUIRE(tb.fan.expanded(6));
  REQUIRE(tb.fan.set_grid(false, tb.t));
  CHECK(fastest_over(tb, 3) < 12000);  // 12 800 px/s before
  CHECK(tb.fan.attached(6));
  CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 6, 7}), tb.fan.angle({Part::Kind::blade, 6}))) > 100);
}

// A blade torn off and left lying has no angle in the fan: leaving the grid
// flew it home to whatever its last capture said (at first, the cover's own
// angle), behind its neighbours, where the rigid ordering swung it back in
// one sweep. It now comes home between its attached neighbours.
TEST_CASE("a blade torn off before the grid comes home between its neighbours, and nothing flies apart", "[fan]") {
  Table tb;
  tb.run(1);
  REQUIRE(tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t));
  const glm::vec2 g = tb.on({Part::Kind::blade, 6}, 0.9f), out = glm::normalize(g - tb.ring());
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 6}, g, tb.t));
  for (int k = 1; k <= 60; ++k) tb.fan.finger_move(1, g + 8.0f * static_cast<float>(k) * out, tb.t += kStep);
  tb.fan.finger_end(9, tb.on({Part::Kind::cover}, 0.5f), {0, 0}, tb.t);
  tb.fan.finger_end(1, g + 480.0f * out, {0, 0}, tb.t += kStep);
  tb.run(2);
  REQUIRE_FALSE(tb.fan.attached(6));
  REQUIRE(tb.fan.set_grid(true, tb.t));
  tb.run(2);
  REQUIRE(tb.fan.set_grid(false, tb.t));
  CHECK(fastest_over(tb, 3) < 12000);
  CHECK(tb.fan.attached(6));
  for (int i = 0; i < tb.fan.blade_count(); ++i) CHECK(tb.rel(i) > 0);  // in order from the cover round
}
