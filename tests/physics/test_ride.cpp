// Riders (World::add_rider): particles carried in the frame of two others,
// and the fan's folded families riding their blades.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "fan_table.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;
using namespace fandeck::fan_test;

namespace {

glm::vec2 perp(glm::vec2 v) { return {-v.y, v.x}; }

// A free rod from (0, 0) to (100, 0), its tip flung sideways, and a rider
// 0.5 along it and 0.1 of its length to the side, on while `ride` holds.
struct Frame {
  World w;
  test::Blade rod = test::add_blade(w, {0, 0}, 0, 100, 1, 1);
  int p = w.add_particle({50, 10}, 2);
  bool ride = true;
  int rider = w.add_rider(p, rod.pivot, rod.tip, {0.5f, 0.1f}, w.add_condition([this](const World&) { return ride; }));
  Frame() {
    w.set_velocity(rod.tip, {0, 300});
    w.set_velocity(rod.pivot, {40, 0});
  }
  glm::vec2 carried(glm::vec2 a, glm::vec2 b) const { return a + 0.5f * (b - a) + 0.1f * perp(b - a); }
};

}  // namespace

TEST_CASE("a rider is carried in its frame at the frame's velocity, and goes on from there when let off",
          "[world][ride]") {
  Frame f;
  const World& w = f.w;
  for (int k = 0; k < 60; ++k) {
    f.w.step();
    REQUIRE(w.riding(f.rider));
    const glm::vec2 want = f.carried(w.x(f.rod.pivot), w.x(f.rod.tip));
    const glm::vec2 v = f.carried(w.velocity(f.rod.pivot), w.velocity(f.rod.tip));
    CHECK(glm::length(w.x(f.p) - want) < 1e-3f);
    CHECK(glm::length(w.velocity(f.p) - v) < 0.05f);
  }
  CHECK(w.asleep(f.p));  // to the constraints it is immovable, as a sleeper
  // Let off: it is simulated again from where the frame took it, at its velocity.
  const glm::vec2 v0 = f.carried(w.velocity(f.rod.pivot), w.velocity(f.rod.tip));
  f.ride = false;
  f.w.conditions_changed();
  f.w.step();
  CHECK_FALSE(w.riding(f.rider));
  CHECK_FALSE(w.asleep(f.p));
  CHECK(glm::length(w.velocity(f.p) - v0) < 5.0f);  // one step of the frame's turn (300 px/s at the tip)
  const glm::vec2 x1 = w.x(f.p), v1 = w.velocity(f.p);
  for (int k = 0; k < 12; ++k) f.w.step();
  CHECK(glm::length(w.x(f.p) - (x1 + v1 * 0.1f)) < 1e-2f);  // free now: a straight line
}

TEST_CASE("a rider does not weigh on its frame: the frame moves bit for bit as with none", "[world][ride]") {
  auto frame_hash = [](bool with_rider) {
    World w;
    const test::Blade rod = test::add_blade(w, {0, 0}, 0, 100, 1, 1);
    const int c = w.add_particle({100, 60}, 1);
    w.add(Distance{.a = rod.tip, .b = c, .rest = 50});  // 10 px too long: a pull on the frame
    w.set_velocity(rod.tip, {0, 200});
    if (with_rider) w.add_rider(w.add_particle({100, 0}, 1), rod.pivot, rod.tip, {1, 0}, w.add_condition([](const World&) { return true; }));
    for (int k = 0; k < 50; ++k) w.step();
    return std::array<glm::vec2, 3>{w.x(rod.pivot), w.x(rod.tip), w.x(c)};
  };
  CHECK(frame_hash(true) == frame_hash(false));
}

TEST_CASE("constraints on riders alone rest while they ride", "[world][ride]") {
  Frame f;
  f.w.add(PointGoal{.p = f.p, .goal = {500, 500}});  // would drag it off at once
  for (int k = 0; k < 10; ++k) f.w.step();
  CHECK(glm::length(f.w.x(f.p) - f.carried(f.w.x(f.rod.pivot), f.w.x(f.rod.tip))) < 1e-3f);
  f.ride = false;
  f.w.conditions_changed();
  f.w.step();
  CHECK(f.w.x(f.p) == glm::vec2{500, 500});  // solved again: the goal has it
}

namespace {

// Largest distance of blade b's sub-blades from their folded places on it.
float off_fold(const Table& tb, int b) {
  const FanParams& P = tb.fan.params();
  const auto [pivot, tip] = tb.fan.particles({Part::Kind::blade, b});
  const glm::vec2 a = tb.x(pivot), e = tb.x(tip) - a;
  const float hinge = (P.blade_length - P.sub_length - 2) / P.blade_length;
  const float at[2] = {hinge, hinge + P.sub_length / P.blade_length};
  float worst = 0;
  for (int j = 0; j < 8; ++j) {
    const auto q = tb.fan.particles({Part::Kind::sub_blade, b, j});
    for (int k = 0; k < 2; ++k) worst = std::max(worst, glm::length(tb.x(q[k]) - (a + at[k] * e)));
  }
  return worst;
}

// Blade 4 leafed to and fro by a finger at 270 px for `seconds`.
void leaf_to_and_fro(Table& tb, double seconds, float& worst) {
  const float a0 = tb.fan.angle({Part::Kind::blade, 4});
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 4}, tb.ring() + 270.0f * unit_at(a0), tb.t));
  for (int k = 1; k <= seconds * 120; ++k) {
    tb.fan.finger_move(1, tb.ring() + 270.0f * unit_at(a0 + deg(20) * std::sin(k * 0.1f)), tb.t += kStep);
    worst = std::max(worst, off_fold(tb, 4));
  }
  tb.fan.finger_end(1, tb.ring() + 270.0f * unit_at(a0), {0, 0}, tb.t);
}

}  // namespace

TEST_CASE("a folded family rides its blade flat while it is leafed, and blooms off it with no jump",
          "[fan][ride]") {
  Table tb;
  tb.run(3);  // asleep: the families get on
  float worst = 0;
  leaf_to_and_fro(tb, 1, worst);
  CHECK(worst < 0.01f);  // solved, the family swung off its blade by pixels each way
  tb.run(2);
  tb.fan.tap({Part::Kind::blade, 4}, tb.t);  // bloom
  const auto tip = tb.fan.particles({Part::Kind::sub_blade, 4, 7})[1];
  glm::vec2 last = tb.x(tip);
  float jump = 0;
  for (int k = 0; k < 180; ++k) {
    tb.fan.advance_to(tb.t += kStep);
    jump = std::max(jump, glm::length(tb.x(tip) - last));
    last = tb.x(tip);
  }
  CHECK(jump < 25);  // px per step: it swings out smoothly
  CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 4, 7}), tb.fan.angle({Part::Kind::blade, 4}))) >
        100);
  tb.fan.tap({Part::Kind::blade, 4}, tb.t);  // fold
  tb.run(4);
  CHECK(off_fold(tb, 4) < 0.5f);
  worst = 0;
  leaf_to_and_fro(tb, 1, worst);
  CHECK(worst < 0.01f);  // folded and still again, it rides again
}
