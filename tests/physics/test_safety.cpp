// Whatever the input, positions stay finite and kinetic energy bounded.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/magic.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;
using fandeck::test::add_blade;
using fandeck::test::deg;

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A little fan: pinned hub, 6 blades, rods, limits, ordering, a grip slot.
struct Scene {
  World w;
  std::vector<test::Blade> blades;
  ConstraintId grip_slot;
  Flight flight;
  explicit Scene(WorldConfig c = {}) : w(c) {
    for (int i = 0; i < 6; ++i)
      blades.push_back(add_blade(w, {400, 400}, deg(25.0f * i), 150, i == 0 ? 0.0f : 1.0f, 1));
    for (int i = 1; i < 6; ++i)
      w.add(Pivot{.p = blades[i].pivot, .a = blades[0].pivot, .b = blades[0].pivot});
    for (int i = 0; i + 1 < 6; ++i)
      w.add(AngleRange{.p = blades[i + 1].pivot, .q = blades[i + 1].tip, .r0 = blades[i].pivot,
                       .r1 = blades[i].tip, .lo = deg(4), .hi = deg(60)});
    w.add(AngleRange{.p = blades[5].pivot, .q = blades[5].tip, .lo = deg(-170), .hi = deg(170)},
          Stiffness::settle(0.3f));
    const int s = w.add_scalar(0.5f, 1);
    w.add(ScalarGoal{.s = s, .goal = 1}, Stiffness::spring(4, 0.2f));
    flight = add_flight(w, blades[3].body);
    grip_slot = add_grip(w);
  }
};
}  // namespace

TEST_CASE("huge velocities, NaN and infinite inputs never poison the world", "[safety]") {
  Scene s;
  World& w = s.w;
  w.set_velocity(s.blades[2].tip, {1e30f, -1e30f});
  w.set_velocity(s.blades[3].tip, {kNaN, 0});
  w.teleport(s.blades[4].tip, {kInf, 0});
  REQUIRE_FALSE(grip(w, s.grip_slot, s.blades[1].pivot, s.blades[1].tip, {kNaN, 0}, {0, 0}));
  REQUIRE_FALSE(grip(w, s.grip_slot, 9999, -3, {0, 0}, {0, 0}));
  w.set_position(s.blades[5].tip, {kNaN, kInf});  // even a direct write
  w.fly(s.flight.first, {kNaN, 0}, 1);  // a goal computed from bad data: ignored
  for (int i = 0; i < 240; ++i) {
    w.step();
    REQUIRE(w.all_finite());
  }
  CHECK(w.kinetic_energy() < 1e12);
}

TEST_CASE("zero-length bodies and coincident particles stay finite", "[safety]") {
  World w;
  auto b = add_blade(w, {100, 100}, 0, 0, 1, 1);  // zero-length rod
  const int c = w.add_particle({100, 100}, 1);  // coincident with both
  w.add(Distance{.a = b.tip, .b = c, .rest = 20, .mode = DistanceMode::at_least});
  w.add(AngleRange{.p = b.pivot, .q = b.tip, .lo = deg(10), .hi = deg(20)});
  w.add(ShapeMatch{.body = b.body});
  w.add(Pivot{.p = c, .a = b.pivot, .b = b.tip, .t = 0.5f});
  const ConstraintId g = add_grip(w);
  REQUIRE(grip(w, g, b.pivot, b.tip, {100, 100}, {100, 100}));
  for (int i = 0; i < 240; ++i) {
    move_grip(w, g, {100.0f + i, 100});
    w.step();
    REQUIRE(w.all_finite());
  }
}

TEST_CASE("a teleport every step and a dock at the grab point stay finite", "[safety]") {
  Scene s;
  World& w = s.w;
  REQUIRE(grip(w, s.grip_slot, s.blades[3].pivot, s.blades[3].tip, w.x(s.blades[3].tip),
               w.x(s.blades[3].tip)));
  fly_body(w, s.flight, {w.x(s.blades[3].pivot), deg(75)}, 0.0);  // dock right under the finger
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1e5f, 1e5f);
  for (int i = 0; i < 600; ++i) {
    w.teleport(s.blades[1 + i % 5].tip, {u(rng), u(rng)});
    w.step();
    REQUIRE(w.all_finite());
  }
}

TEST_CASE("property: 10^6 random grabs, flicks and teleports keep the world finite and bounded",
          "[safety][property]") {
  const int steps = 1000000;
  WorldConfig c;
  c.damping_per_s = 0.5f;
  Scene s(c);
  World& w = s.w;
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> pos(-2000, 3000), vel(-1e6f, 1e6f), unit(0, 1);
  std::uniform_int_distribution<int> blade(0, 5), action(0, 99);
  double max_energy = 0;
  const double bound = 0.5 * 12 * double(c.max_speed) * c.max_speed;  // 12 unit masses at max speed
  for (int i = 0; i < steps; ++i) {
    const int a = action(rng);
    const auto& b = s.blades[blade(rng)];
    if (a < 3) {
      grip(w, s.grip_slot, b.pivot, b.tip, w.x(b.tip), {pos(rng), pos(rng)});
    } else if (a < 20) {
      move_grip(w, s.grip_slot, {pos(rng), pos(rng)});
    } else if (a < 22) {
      release_grip(w, s.grip_slot, {vel(rng), vel(rng)});
    } else if (a < 24) {
      w.set_velocity(b.tip, {vel(rng), vel(rng)});
    } else if (a < 25) {
      w.teleport(b.tip, {pos(rng), pos(rng)});
    } else if (a < 26) {
      fly_body(w, s.flight, {{pos(rng), pos(rng)}, unit(rng) * 7}, unit(rng));
    } else if (a < 27) {
      land(w, s.flight);
    }
    w.step();
    if ((i & 1023) == 0 || i == steps - 1) {
      REQUIRE(w.all_finite());
      max_energy = std::max(max_energy, w.kinetic_energy());
      REQUIRE(max_energy <= bound);
    }
  }
  CHECK(w.all_finite());
}
