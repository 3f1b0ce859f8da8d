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

TEST_CASE("a free particle keeps its velocity; no gravity by default", "[world]") {
  World w;
  const int p = w.add_particle({100, 100}, 1);
  w.set_velocity(p, {120, -60});
  for (int i = 0; i < 120; ++i) w.step();  // one second
  CHECK(w.x(p).x == Approx(220).margin(1e-3));
  CHECK(w.x(p).y == Approx(40).margin(1e-3));
  CHECK(w.velocity(p).x == Approx(120).margin(1e-2));
}

TEST_CASE("damping is a per-second rate", "[world]") {
  for (int hz : {60, 240}) {
    WorldConfig c;
    c.step_hz = hz;
    c.damping_per_s = 2;
    World w(c);
    const int p = w.add_particle({0, 0}, 1);
    w.set_velocity(p, {100, 0});
    for (int i = 0; i < hz; ++i) w.step();
    CHECK(glm::length(w.velocity(p)) == Approx(100 * std::exp(-2.0)).epsilon(0.02));
  }
}

TEST_CASE("rigid distance holds a rod; a spring with a rest length returns to it", "[world]") {
  World w;
  const int a = w.add_particle({0, 0}, 0);
  const int b = w.add_particle({50, 0}, 1);
  w.add(Distance{.a = a, .b = b, .rest = 100});
  w.step();
  CHECK(glm::length(w.x(b) - w.x(a)) == Approx(100).margin(1e-3));

  World s;
  const int c = s.add_particle({0, 0}, 0);
  const int d = s.add_particle({150, 0}, 1);
  s.add(Distance{.a = c, .b = d, .rest = 100}, Stiffness::settle(0.2f));
  s.step();
  const float after_one = glm::length(s.x(d) - s.x(c));
  CHECK(after_one > 140);  // soft: not there at once
  for (int i = 0; i < 120; ++i) s.step();
  CHECK(glm::length(s.x(d) - s.x(c)) == Approx(100).margin(0.5));
}

TEST_CASE("collision by projection pushes discs apart, leaves separated ones alone", "[world]") {
  World w;
  const int a = w.add_particle({0, 0}, 1);
  const int b = w.add_particle({10, 0}, 1);
  const int c = w.add_particle({100, 0}, 1);
  w.add(Distance{.a = a, .b = b, .rest = 30, .mode = DistanceMode::at_least});
  w.add(Distance{.a = b, .b = c, .rest = 30, .mode = DistanceMode::at_least});
  w.step();
  CHECK(glm::length(w.x(b) - w.x(a)) == Approx(30).margin(1e-3));
  CHECK(w.x(a).x == Approx(-10).margin(1e-3));  // equal masses share the push
  CHECK(w.x(c).x == Approx(100));
}

TEST_CASE("a pivot keeps a particle on a point of another body", "[world]") {
  World w;
  auto parent = add_blade(w, {0, 0}, 0, 200, 0, 1);
  const int child = w.add_particle({50, 50}, 1);
  w.add(Pivot{.p = child, .a = parent.pivot, .b = parent.tip, .t = 0.75f});
  for (int i = 0; i < 30; ++i) {
    w.step();
    const glm::vec2 on = w.x(parent.pivot) + 0.75f * (w.x(parent.tip) - w.x(parent.pivot));
    REQUIRE(glm::length(w.x(child) - on) < 1e-3f);
  }
  CHECK(glm::length(w.x(parent.tip) - w.x(parent.pivot)) == Approx(200).margin(0.5));
  CHECK(w.x(child).y > 1);  // the child pulled the parent round a little
}

TEST_CASE("wrapped angles: 10 degrees and 350 degrees are 20 apart", "[world][angle]") {
  CHECK(wrapped_difference(deg(10), deg(350)) == Approx(deg(20)));
  CHECK(wrapped_difference(deg(350), deg(10)) == Approx(deg(-20)));
  CHECK(wrapped_difference(deg(180), deg(-180)) == Approx(0).margin(1e-6));
  // A rotation goal of 10 deg from 350 deg turns the short way (clockwise 20).
  World w;
  auto b = add_blade(w, {0, 0}, deg(350), 100, 0, 1);
  w.add(AngleRange{.p = b.pivot, .q = b.tip, .lo = deg(10), .hi = deg(10)}, Stiffness::settle(0.2f));
  float max_excursion = 0;
  for (int i = 0; i < 120; ++i) {
    w.step();
    max_excursion = std::max(max_excursion,
                             std::fabs(wrapped_difference(blade_angle(w, b), deg(0))));
  }
  CHECK(wrapped_difference(blade_angle(w, b), deg(10)) == Approx(0).margin(deg(0.5f)));
  CHECK(max_excursion < deg(12));  // never went round the long way
}

TEST_CASE("angle limits hold a blade relative to its parent", "[world][angle]") {
  World w;
  auto hub = add_blade(w, {0, 0}, deg(90), 100, 0, 0);  // fixed reference: pointing down
  auto b = add_blade(w, {0, 0}, deg(90), 100, 0, 1);
  w.add(AngleRange{.p = b.pivot, .q = b.tip, .r0 = hub.pivot, .r1 = hub.tip, .lo = deg(-30), .hi = deg(30)});
  w.set_velocity(b.tip, {-3000, 0});  // swing hard toward +angle side (clockwise is +)
  for (int i = 0; i < 60; ++i) {
    w.step();
    const float rel = wrapped_difference(blade_angle(w, b), deg(90));
    REQUIRE(rel >= deg(-30.5f));
    REQUIRE(rel <= deg(30.5f));
  }
}

TEST_CASE("ordering force field: a blade pushed round never passes its neighbour", "[world][angle]") {
  World w;
  std::vector<test::Blade> bl;
  for (int i = 0; i < 5; ++i) bl.push_back(add_blade(w, {0, 0}, deg(20.0f * i), 100, 0, 1));
  for (int i = 0; i + 1 < 5; ++i)
    w.add(AngleRange{.p = bl[i + 1].pivot, .q = bl[i + 1].tip, .r0 = bl[i].pivot, .r1 = bl[i].tip,
                     .lo = deg(5), .hi = deg(180)});
  const int finger = 0;
  (void)finger;
  // Drive blade 0 clockwise by 200 degrees; all others must stay ahead by 5.
  for (int s = 0; s < 240; ++s) {
    const float a = deg(200.0f * s / 240);
    w.set_inverse_mass(bl[0].tip, 0);
    w.teleport(bl[0].tip, 100.0f * unit_at(a));
    w.step();
    for (int i = 0; i + 1 < 5; ++i)
      REQUIRE(wrapped_difference(blade_angle(w, bl[i + 1]), blade_angle(w, bl[i])) >= deg(4.5f));
  }
}

TEST_CASE("scalar range couples an angle range to a custom property", "[world][scalar]") {
  World w;
  auto hub = add_blade(w, {0, 0}, 0, 100, 0, 0);
  auto b = add_blade(w, {0, 0}, 0, 100, 0, 1);
  const int open = w.add_scalar(0, 0);  // pinned scalar: drives the range one way
  w.add(AngleRange{.p = b.pivot, .q = b.tip, .r0 = hub.pivot, .r1 = hub.tip, .lo = 0, .hi = 0,
                   .scalar = open, .lo_per_scalar = deg(60), .hi_per_scalar = deg(60)},
        Stiffness::settle(0.1f));
  for (int i = 0; i < 60; ++i) w.step();
  CHECK(blade_angle(w, b) == Approx(0).margin(1e-3));
  w.set_scalar(open, 1);
  for (int i = 0; i < 120; ++i) w.step();
  CHECK(blade_angle(w, b) == Approx(deg(60)).margin(deg(0.5f)));
}

TEST_CASE("scalar goal and range act on custom properties", "[world][scalar]") {
  World w;
  const int s = w.add_scalar(0.2f, 1);
  w.add(ScalarGoal{.s = s, .goal = 2}, Stiffness::settle(0.1f));
  w.add(ScalarRange{.s = s, .lo = 0, .hi = 1});
  for (int i = 0; i < 120; ++i) w.step();
  CHECK(w.scalar(s) == Approx(1).margin(1e-4));
}

TEST_CASE("a condition switches its constraints on and off each substep", "[world]") {
  World w;
  const int p = w.add_particle({0, 0}, 1);
  bool held = false;
  const int cond = w.add_condition([&](const World&) { return held; });
  w.add(PointGoal{.p = p, .goal = {50, 0}}, Stiffness::rigid(), cond);
  w.step();
  CHECK(w.x(p).x == 0);
  held = true;
  w.step();
  CHECK(w.x(p).x == Approx(50));
}

namespace {
// A particle pulled to x = 50 while its owner's flag is up (state outside
// the world, as the fan's fingers and modes are).
struct Flagged {
  World w;
  int p = w.add_particle({0, 0}, 1);
  bool up = false;
  int reads = 0;
  Flagged() {
    const int cond = w.add_condition([this](const World&) { return ++reads, up; });
    w.add(PointGoal{.p = p, .goal = {50, 0}}, Stiffness::rigid(), cond);
  }
  void step(bool poll) {  // poll: read the conditions before every step, as the world once did
    if (poll) w.conditions_changed();
    w.step();
  }
};
}  // namespace

TEST_CASE("an asleep world reads its conditions again only when told, and acts on them at the next step",
          "[world][sleep]") {
  Flagged told, polled, deaf;
  for (int i = 0; i < 60; ++i) told.step(false), polled.step(true), deaf.step(false);
  REQUIRE(told.w.asleep());
  const int reads = told.reads;
  const std::uint64_t still = told.w.hash();
  for (int i = 0; i < 120; ++i) told.step(false), polled.step(true), deaf.step(false);
  CHECK(told.reads == reads);  // an idle step reads nothing
  CHECK(told.w.hash() == still);
  told.up = polled.up = deaf.up = true;
  told.w.conditions_changed();
  told.step(false), polled.step(true), deaf.step(false);
  CHECK(told.w.x(told.p).x == Approx(50));  // told: picked up at the next step
  CHECK(deaf.w.x(deaf.p).x == 0);           // not told: the asleep world did not look
  for (int i = 0; i < 120; ++i) told.step(false), polled.step(true);
  CHECK(told.w.hash() == polled.w.hash());  // and as if it had polled all along
  CHECK(told.w.asleep());
}

// Falling asleep freezes a particle exactly (zero velocity) after the step
// has read its conditions: the next step must read them again.
TEST_CASE("a condition that comes true as a particle falls asleep acts at the next step", "[world][sleep]") {
  World w;
  const int p = w.add_particle({0, 0}, 1);
  w.set_velocity(p, {0.3f, 0});  // a creep under the sleep speed
  const int stopped = w.add_condition([p](const World& v) { return v.velocity(p).x == 0; });
  w.add(PointGoal{.p = p, .goal = {50, 0}}, Stiffness::rigid(), stopped);  // once it stops, home
  while (!w.asleep() && w.steps() < 100) w.step();
  REQUIRE(w.asleep());
  CHECK(w.x(p).x < 1);
  w.step();
  CHECK(w.x(p).x == Approx(50));
}

TEST_CASE("bounds, centre goal and shape matching", "[world]") {
  World w;
  const int p = w.add_particle({500, -20}, 1);
  w.add(Bounds{.p = p, .lo = {0, 0}, .hi = {400, 300}});
  w.step();
  CHECK(w.x(p).x == Approx(400));
  CHECK(w.x(p).y == Approx(0));

  World s;
  const glm::vec2 tri[3] = {{0, 0}, {40, 0}, {0, 30}};
  const float ws[3] = {1, 1, 1};
  const int b = s.add_body(tri, ws);
  s.add(ShapeMatch{.body = b});
  const ConstraintId goal = s.add(CentreGoal{.body = b, .goal = {200, 100}}, Stiffness::settle(0.2f));
  s.set_position(1, s.x(1) + glm::vec2{15, -10});  // dent the shape
  for (int i = 0; i < 240; ++i) s.step();
  CHECK(s.centre(b).x == Approx(200).margin(0.5));
  CHECK(glm::length(s.x(1) - s.x(0)) == Approx(40).margin(0.5));
  CHECK(glm::length(s.x(2) - s.x(0)) == Approx(30).margin(0.5));
  (void)goal;
}

namespace {
struct Fence {
  int p;
  glm::vec2 centre;
  float radius;
};
void fence(World& w, void* user, float k) {
  auto& f = *static_cast<Fence*>(user);
  const glm::vec2 d = w.x(f.p) - f.centre;
  const float l = glm::length(d);
  if (l > f.radius) w.set_position(f.p, w.x(f.p) - k * (l - f.radius) / l * d);
}
}  // namespace

TEST_CASE("a custom constraint is a function and a slot (the header's example)", "[world]") {
  World w;
  const int p = w.add_particle({400, 300}, 1);
  Fence f{p, {400, 300}, 50};
  w.add(Custom{.fn = fence, .user = &f});
  w.set_velocity(p, {1000, 0});
  for (int i = 0; i < 60; ++i) {
    w.step();
    REQUIRE(glm::length(w.x(p) - f.centre) <= 50.01f);
  }
}

TEST_CASE("resting particles sleep, and wake the moment anything pushes them", "[world][sleep]") {
  WorldConfig c;
  c.damping_per_s = 6;  // pushed blades glide to a stop
  World w(c);
  std::vector<test::Blade> bl;
  for (int i = 0; i < 6; ++i) bl.push_back(add_blade(w, {0, 0}, deg(20.0f * i), 100, 0, 1));
  for (int i = 0; i + 1 < 6; ++i)
    w.add(AngleRange{.p = bl[i + 1].pivot, .q = bl[i + 1].tip, .r0 = bl[i].pivot, .r1 = bl[i].tip,
                     .lo = deg(10), .hi = deg(180), .shock = true});
  for (int i = 0; i < 60; ++i) w.step();
  CHECK(w.at_rest());
  CHECK(w.asleep(bl[3].tip));
  const std::uint64_t frozen = w.hash();
  for (int i = 0; i < 60; ++i) w.step();
  CHECK(w.hash() == frozen);  // resting means bit-for-bit still
  // A finger drives blade 0 round: every sleeping neighbour is pushed on time.
  const ConstraintId g = add_grip(w);
  REQUIRE(grip(w, g, bl[0].pivot, bl[0].tip, w.x(bl[0].tip), w.x(bl[0].tip)));
  for (int s = 1; s <= 120; ++s) {
    move_grip(w, g, 100.0f * unit_at(deg(90.0f * s / 120)));
    w.step();
    for (int i = 0; i + 1 < 6; ++i)
      REQUIRE(wrapped_difference(blade_angle(w, bl[i + 1]), blade_angle(w, bl[i])) >= deg(9.5f));
  }
  CHECK(blade_angle(w, bl[5]) >= deg(139));
  CHECK_FALSE(w.at_rest());
  // A direct write to a resting particle is noticed too.
  release_grip(w, g, {0, 0});
  for (int i = 0; i < 360; ++i) w.step();
  REQUIRE(w.asleep(bl[3].tip));
  w.set_position(bl[3].tip, {0, 300});  // far off its rod
  w.step();
  CHECK(glm::length(w.x(bl[3].tip)) == Approx(100).margin(0.5));
}

TEST_CASE("an ordering crossed by 30 degrees pushes apart at most 4 degrees a sweep, not at once", "[world]") {
  WorldConfig c;
  c.sleep = false;
  World w(c);  // 4 sweeps a step
  const test::Blade a = add_blade(w, {0, 0}, 0, 100, 0, 1), b = add_blade(w, {0, 0}, deg(-20), 100, 0, 1);
  // b must lie at least 10 degrees past a: it is 30 short, as a record
  // switched on far from satisfied finds it.
  w.add(AngleRange{.p = b.pivot, .q = b.tip, .r0 = a.pivot, .r1 = a.tip, .lo = deg(10), .hi = deg(180), .shock = true});
  auto gap = [&] { return wrapped_difference(blade_angle(w, b), blade_angle(w, a)); };
  w.step();
  // Four sweeps of at most 4 degrees: the gap opens by 16 at most (shared
  // between the two: each blade turns at most 16).
  CHECK(gap() <= deg(-20 + 16.1f));
  CHECK(gap() > deg(-20 + 8));  // it does push
  CHECK(std::fabs(wrapped_difference(blade_angle(w, a), 0)) <= deg(16.1f));
  for (int i = 0; i < 10; ++i) w.step();
  CHECK(gap() >= deg(9.9f));  // and closes in within a few steps
}
