// Lightened records (World::lighten): solved in the last light_iterations
// sweeps of a substep while their condition holds; and the fan's folded
// families trailing their blades that way while the fan opens or closes.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "fan_table.h"
#include "physics/world.h"

using namespace fandeck;
using namespace fandeck::fan_test;

namespace {

// A pinned particle, a chain of two rods from it, the free end pulled
// sideways by a spring; the outer rod is lightened while `light` holds.
struct Chain {
  World w;
  int pin, a, b, c;
  ConstraintId inner, outer;
  bool light = true;
  explicit Chain(bool lighten = true) : w([] {
    WorldConfig k;
    k.iterations = 8;
    k.light_iterations = 4;
    k.sleep = false;
    return k;
  }()) {
    pin = w.add_particle({0, 0}, 0);
    a = w.add_particle({100, 0}, 1);
    b = w.add_particle({200, 0}, 1);
    c = w.add_particle({200, 150}, 0);  // where the spring pulls
    w.add(Distance{.a = b, .b = c, .rest = 0}, Stiffness::spring(4, 0.5f));
    inner = w.add(Distance{.a = pin, .b = a, .rest = 100});
    outer = w.add(Distance{.a = a, .b = b, .rest = 100});
    if (lighten) w.lighten(outer, w.add_condition([this](const World&) { return light; }));
  }
  float error(ConstraintId id) const {
    const Distance& d = w.get<Distance>(id);
    return std::fabs(glm::length(w.x(d.b) - w.x(d.a)) - d.rest);
  }
};

}  // namespace

TEST_CASE("a lightened record whose condition is false is solved in every sweep, bit for bit", "[world][lighten]") {
  Chain lit, plain(false);
  lit.light = false;
  for (int k = 0; k < 60; ++k) lit.w.step(), plain.w.step();
  CHECK(lit.w.hash() == plain.w.hash());
}

TEST_CASE("a lightened record sits out the early sweeps while its condition holds, and trails for it",
          "[world][lighten]") {
  Chain lit, plain(false);
  float trail_lit = 0, trail_plain = 0;
  for (int k = 0; k < 30; ++k) {
    lit.w.step(), plain.w.step();
    trail_lit = std::max(trail_lit, lit.error(lit.outer));
    trail_plain = std::max(trail_plain, plain.error(plain.outer));
  }
  // Solved in 4 of the 8 sweeps, the outer rod gives more to the spring
  // (about 1.7 px against 0.4) and still holds the chain.
  CHECK(trail_lit > 3 * trail_plain);
  CHECK(trail_lit < 5);
  // Its condition turned false, it is solved in every sweep again: the two
  // chains come to the same rest.
  lit.light = false;
  lit.w.conditions_changed();
  for (int k = 0; k < 600; ++k) lit.w.step(), plain.w.step();
  CHECK(lit.error(lit.outer) == Approx(plain.error(plain.outer)).margin(1e-3));
  CHECK(glm::length(lit.w.x(lit.b) - plain.w.x(plain.b)) < 0.01f);
}

TEST_CASE("while a tap opens the fan, every folded sub-blade stays on its blade's hinge", "[fan][lighten]") {
  Table tb;
  tb.fan.tap({Part::Kind::cover}, tb.t);
  tb.run(2);
  REQUIRE(tb.fan.open() == 0);
  // Where each sub-blade's hinge sits in its blade's frame, folded at rest.
  auto in_frame = [&](int i, int j) {
    const glm::vec2 p = tb.on({Part::Kind::blade, i}, 0), e = tb.on({Part::Kind::blade, i}, 1) - p;
    const glm::vec2 d = tb.on({Part::Kind::sub_blade, i, j}, 0) - p;
    const float len = glm::length(e);
    return glm::vec2{glm::dot(d, e) / len, (e.x * d.y - e.y * d.x) / len};  // px along, px aside
  };
  const glm::vec2 rest = in_frame(0, 0);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  float worst = 0;
  for (int k = 0; k < 120; ++k) {
    tb.t += kStep;
    tb.fan.advance_to(tb.t);
    for (int i = 0; i < tb.fan.blade_count(); ++i)
      for (int j = 0; j < 8; ++j) worst = std::max(worst, glm::length(in_frame(i, j) - rest));
  }
  CHECK(tb.fan.open() > 0.9f);
  // px: 0.36 (0.18 with the families solved in every sweep): no gap shows.
  CHECK(worst < 0.5f);
}
