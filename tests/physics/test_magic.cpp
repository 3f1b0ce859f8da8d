#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/magic.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;
using fandeck::test::add_blade;
using fandeck::test::blade_angle;
using fandeck::test::deg;

TEST_CASE("super-strength grab: the touched point follows the finger, others still act", "[magic]") {
  World w;
  auto b = add_blade(w, {400, 400}, 0, 200, 0, 1);
  auto n = add_blade(w, {400, 400}, deg(30), 200, 0, 1);  // a neighbour ahead
  w.add(AngleRange{.p = n.pivot, .q = n.tip, .r0 = b.pivot, .r1 = b.tip, .lo = deg(10), .hi = deg(180)});
  const ConstraintId g = add_grip(w);
  REQUIRE(grip(w, g, b.pivot, b.tip, {550, 400}, {550, 400}));  // 3/4 along the blade
  const float r = 150;
  double worst = 0;
  const double omega = 500.0 / r;  // the finger circles the pivot at 500 px/s
  for (int i = 1; i <= 40; ++i) {  // 0.33 s: 64 degrees
    const float a = static_cast<float>(omega * i / 120.0);
    const glm::vec2 f = glm::vec2{400, 400} + r * unit_at(a);
    move_grip(w, g, f);
    w.step();
    worst = std::max(worst, static_cast<double>(glm::length(gripped_point(w, g) - f)));
    REQUIRE(glm::length(w.x(b.tip) - w.x(b.pivot)) == Approx(200).margin(0.5));  // the rod acts
    REQUIRE(wrapped_difference(blade_angle(w, n), blade_angle(w, b)) >= deg(9.5f));  // so does ordering
  }
  CHECK(worst <= 1.0);
  CHECK(blade_angle(w, n) >= deg(73));  // pushed ahead
  // A weak grip yields to the ordering instead of pushing through.
  World v;
  auto b2 = add_blade(v, {0, 0}, 0, 200, 0, 1);
  auto n2 = add_blade(v, {0, 0}, deg(30), 200, 0, 0);  // a pinned neighbour
  v.add(AngleRange{.p = n2.pivot, .q = n2.tip, .r0 = b2.pivot, .r1 = b2.tip, .lo = deg(10), .hi = deg(180)});
  const ConstraintId weak = add_grip(v, Stiffness::lerp(0.05f));
  REQUIRE(grip(v, weak, b2.pivot, b2.tip, {150, 0}, 150.0f * unit_at(deg(60))));
  for (int i = 0; i < 60; ++i) v.step();
  CHECK(blade_angle(v, b2) < deg(22));
}

TEST_CASE("release with a velocity, through the previous position", "[magic]") {
  World w;
  auto b = add_blade(w, {0, 0}, 0, 100, 1, 1);
  const ConstraintId g = add_grip(w);
  REQUIRE(grip(w, g, b.pivot, b.tip, {50, 0}, {50, 0}));
  w.step();
  release_grip(w, g, {0, 600});
  CHECK(w.velocity(b.pivot).y == Approx(600).margin(1e-2));
  CHECK(w.velocity(b.tip).y == Approx(600).margin(1e-2));
  const glm::vec2 before = w.centre(b.body);
  for (int i = 0; i < 12; ++i) w.step();
  CHECK(w.centre(b.body).y - before.y == Approx(60).margin(0.1));
}

TEST_CASE("teleport moves both positions: no velocity gained", "[magic]") {
  World w;
  const int p = w.add_particle({0, 0}, 1);
  w.set_velocity(p, {10, 0});
  w.teleport(p, {500, 500});
  CHECK(w.velocity(p).x == Approx(10).margin(0.02));
  w.step();
  CHECK(w.x(p).x == Approx(500 + 10.0 / 120).margin(1e-3));
  auto b = add_blade(w, {0, 0}, 0, 100, 1, 1);
  w.place_body(b.body, {{300, 300}, deg(90)});
  CHECK(w.x(b.tip).y == Approx(400).margin(1e-3));
  CHECK(glm::length(w.velocity(b.tip)) == 0);
}

TEST_CASE("telekinesis arrives by the deadline, colliding on the way", "[magic]") {
  World w;
  auto b = add_blade(w, {0, 0}, 0, 100, 1, 1);
  const Flight f = add_flight(w, b.body);
  // An obstacle sits on the straight path of the tip: a pinned disc.
  const int rock = w.add_particle({250, 50}, 0);
  w.add(Distance{.a = rock, .b = b.tip, .rest = 40, .mode = DistanceMode::at_least});
  fly_body(w, f, {{400, 0}, deg(90)}, 0.5);
  float closest = 1e9f;
  for (int i = 0; i < 59; ++i) {
    w.step();
    closest = std::min(closest, glm::length(w.x(b.tip) - w.x(rock)));
    REQUIRE_FALSE(arrived(w, f));
  }
  CHECK(closest >= 39.9f);  // it went round the rock
  w.step();                 // t = 0.5 s
  CHECK(arrived(w, f));
  CHECK(w.x(b.pivot).x == Approx(400).margin(1e-3));
  CHECK(w.x(b.tip).y == Approx(100).margin(1e-3));
  land(w, f);
  w.step();
  CHECK(glm::length(w.velocity(b.tip)) < 1);  // arrives at rest
}

TEST_CASE("lucky shot: inside the aim cone it docks with the dock's rotation, outside not", "[magic]") {
  const glm::vec2 dock{600, 300};
  const float damping = 3;
  int captured_in = 0, captured_out = 0;
  for (int k = -5; k <= 5; ++k) {
    const glm::vec2 from{100, 300};
    const float aim_in = deg(3.5f * k);   // within +-17.5 degrees
    const float aim_out = deg(30 + 5.0f * std::abs(k));
    const ShotVerdict in = judge_shot(from, 1500.0f * unit_at(aim_in), dock, damping);
    const ShotVerdict out = judge_shot(from, 1500.0f * unit_at(k < 0 ? -aim_out : aim_out), dock, damping);
    captured_in += in.capture;
    captured_out += out.capture;
  }
  CHECK(captured_in == 11);
  CHECK(captured_out == 0);
  CHECK_FALSE(judge_shot({100, 300}, {50, 0}, dock, damping).capture);  // a drop, not a throw

  // Capture and draw in: the blade lands on the dock at the dock's rotation.
  WorldConfig c;
  c.damping_per_s = damping;
  World w(c);
  auto b = add_blade(w, {100, 300}, deg(200), 120, 1, 1);
  const Flight f = add_flight(w, b.body);
  const glm::vec2 v = 1500.0f * unit_at(deg(12));
  w.set_body_velocity(b.body, v);
  const ShotVerdict verdict = judge_shot(w.x(b.pivot), v, dock, damping);
  REQUIRE(verdict.capture);
  fly_body(w, f, {dock, deg(-90)}, verdict.arrive_s);
  for (int i = 0; i < static_cast<int>(verdict.arrive_s * 120) + 2; ++i) w.step();
  CHECK(glm::length(w.x(b.pivot) - dock) < 1e-3f);
  CHECK(wrapped_difference(blade_angle(w, b), deg(-90)) == Approx(0).margin(1e-3));
}

TEST_CASE("morph changes a body's size over time", "[magic]") {
  World w;
  auto b = add_blade(w, {0, 0}, 0, 100, 0, 1);
  w.morph_body(b.body, 2.0f, 0.5);
  for (int i = 0; i < 30; ++i) w.step();
  const float mid = glm::length(w.x(b.tip) - w.x(b.pivot));
  CHECK(mid > 120);
  CHECK(mid < 180);
  for (int i = 0; i < 31; ++i) w.step();
  CHECK(glm::length(w.x(b.tip) - w.x(b.pivot)) == Approx(200).margin(0.01));

  World s;  // a shape-matched triangle grows too
  const glm::vec2 tri[3] = {{0, 0}, {40, 0}, {0, 30}};
  const float ws[3] = {1, 1, 1};
  const int t = s.add_body(tri, ws);
  s.add(ShapeMatch{.body = t});
  s.morph_body(t, 0.5f, 0.25);
  for (int i = 0; i < 60; ++i) s.step();
  CHECK(glm::length(s.x(1) - s.x(0)) == Approx(20).margin(0.2));
}

TEST_CASE("absolute magic: strength 1 wins over everything before it", "[magic]") {
  World w;
  const int p = w.add_particle({0, 0}, 1);
  const int anchor = w.add_particle({0, 0}, 0);
  w.add(Distance{.a = anchor, .b = p, .rest = 0}, Stiffness::settle(0.05f));
  w.add(PointGoal{.p = p, .goal = {300, 200}}, Stiffness::rigid());
  for (int i = 0; i < 5; ++i) {
    w.step();
    CHECK(w.x(p).x == Approx(300));
    CHECK(w.x(p).y == Approx(200));
  }
}
