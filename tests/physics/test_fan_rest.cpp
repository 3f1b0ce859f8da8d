// A fan left alone comes to rest where it was, whatever was done to it
// before (the soak's "fan at rest at the end"): sequences of intents found
// by bench-soak that once left the whole fan flying off.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "physics/fan.h"

using namespace fandeck;

namespace {

struct Clock {
  Fan& fan;
  std::int64_t t = 0;
  void run(double seconds) {
    t += static_cast<std::int64_t>(seconds * 1e6);
    fan.advance_to(t);
  }
};

glm::vec2 ring(const Fan& fan) { return fan.world().x(fan.particles({Part::Kind::cover})[0]); }

}  // namespace

TEST_CASE("closing the fan after a re-orient leaves it at rest where it stood", "[fan][rest]") {
  // bench-soak --seed 2: a double tap re-orients the fan, it settles, then a
  // tap on the cover closes it. The re-orient's per-blade springs still held
  // every blade at its open slot, against the ordering that now stacks them,
  // and with the cover's anchor off the fight drove the whole fan off screen.
  Fan fan;
  Clock clock{fan};
  clock.run(3);
  REQUIRE(fan.at_rest());
  REQUIRE(fan.reorient(4, clock.t));
  clock.run(4);
  const glm::vec2 before = ring(fan);
  fan.tap({Part::Kind::cover}, clock.t);  // close
  clock.run(10);
  CHECK(fan.open() == Approx(0).margin(0.01));
  CHECK(glm::length(ring(fan) - before) < 20);
  CHECK(fan.world().kinetic_energy() < 1);
  CHECK(fan.at_rest());
  fan.tap({Part::Kind::cover}, clock.t);  // and open again
  clock.run(10);
  CHECK(fan.open() == Approx(1).margin(0.01));
  CHECK(glm::length(ring(fan) - before) < 20);
  CHECK(fan.at_rest());
}
