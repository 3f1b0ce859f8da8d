// A fan left alone comes to rest where it was, whatever was done to it
// before (the soak's "fan at rest at the end"): sequences of intents found
// by bench-soak that once left the whole fan flying off.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "physics/angle.h"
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

// The soak's fan at 1920x1080 (0.39 of the shorter side), its ring and cover where the soak found them.
FanParams soak_sizes(glm::vec2 ring, float cover_deg) {
  FanParams p;
  p.blade_length = 421.2f, p.blade_width = 84.24f, p.sub_length = 238.7f, p.sub_width = 56.16f;
  p.ring = ring, p.cover_deg = cover_deg;
  return p;
}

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

// bench-soak --seed 3 (and 1): a one-finger drag on a closed fan's cover
// whose first move turns it away from the blades by ~4 degrees in one step
// (the recogniser starts the drag only past its threshold, so the first
// move is a jump of ~16 px) sends the whole fan spinning: within one step
// the kinetic energy goes from 0 to ~1e10 and the cover turns ~17 degrees,
// not the 4 asked: the cover's maximum gap pushed the open state, which
// pushed the cover on (a loop with a gain above 1). Fixed in the fan's
// table: only the minimum gap and the slot spring move the open state.
TEST_CASE("a quick first turn of a closed fan's cover opens it without sending the fan spinning",
          "[fan][rest][spin]") {
  const FanParams p = soak_sizes({640, 640}, -64);
  Fan fan(demo_catalogue(), p);
  Clock clock{fan};
  fan.resize(1920, 1080, clock.t);
  clock.run(3);
  fan.tap({Part::Kind::cover}, clock.t);  // close
  clock.run(5);
  REQUIRE(fan.open() == Approx(0).margin(0.01));
  REQUIRE(fan.at_rest());
  const auto [a, b] = fan.particles({Part::Kind::cover});
  glm::vec2 at = fan.world().x(a) + 0.5f * (fan.world().x(b) - fan.world().x(a));
  REQUIRE(fan.finger_begin(1, {Part::Kind::cover}, at, clock.t));
  double worst = 0;
  for (int k = 0; k < 30; ++k) {  // up and to the left, ~1800 px/s: away from the blades
    clock.t += 9009;
    at += glm::vec2{-12, -11};
    fan.finger_move(1, at, clock.t);
    worst = std::max(worst, fan.world().kinetic_energy());
  }
  // Turned ~90 degrees away from the blades, the cover has opened the fan
  // (the paper's cover drag), rather than swinging the blades along.
  CHECK(fan.open() > 0.9f);
  fan.finger_end(1, at, {0, 0}, clock.t);
  // The ring (200x a blade) following a finger at 1800 px/s has ~3e8; a
  // spinning fan has 1e10.
  CHECK(worst < 1e9);
  clock.run(10);
  CHECK(fan.at_rest());
}

// bench-soak --seed 2 at t~7732 s: the open fan's ring stands off the right
// edge (1993, 220); a long press on the cover turns the grid on, and in that
// step the kinetic energy jumps from ~30 to 6.7e9, then stays at 1e9..2e9
// for over a minute: the blades never settle into their cells.
TEST_CASE("turning the grid on with the fan's ring off the screen's edge brings every blade to rest in its cell",
          "[fan][rest][grid]") {
  const FanParams p = soak_sizes({1993, 220}, -123.2f);
  Fan fan(demo_catalogue(), p);
  Clock clock{fan};
  fan.resize(1920, 1080, clock.t);
  clock.run(3);
  const int last = fan.blade_count() - 1;  // bloomed, its tip 500 px past the edge
  fan.tap({Part::Kind::blade, last}, clock.t);
  clock.run(3);
  REQUIRE(fan.open() == Approx(1).margin(0.01));
  REQUIRE(fan.expanded(last));
  REQUIRE(fan.at_rest());
  REQUIRE(fan.set_grid(true, clock.t));
  double worst = 0;
  for (int k = 0; k < 600; ++k) {  // 5 s
    clock.run(1.0 / 120);
    worst = std::max(worst, fan.world().kinetic_energy());
  }
  INFO("peak kinetic energy " << worst);
  // The grid pulls each sub-blade too (a family weighs five blades): from on
  // screen a grid flight peaks at 4e8..8e8, from off it 1.7e9 (the fault
  // peaked at 6.7e9 and never settled).
  CHECK(worst < 4e9);
  CHECK(fan.at_rest());
  for (int i = 0; i < fan.blade_count(); ++i) {
    const auto [a, b] = fan.particles({Part::Kind::blade, i});
    for (int q : {a, b}) {
      const glm::vec2 x = fan.world().x(q);
      CHECK(x.x >= 0);
      CHECK(x.x <= 1920);
      CHECK(x.y >= 0);
      CHECK(x.y <= 1080);
    }
  }
}

// bench-soak --seed 2 at t~7734.9 s: two fingers of a lock, both clamped to
// the same point on the screen's right edge, land on a blade near its side
// (0.3 of the way out, 37 px off its axis); the drag's first move asks the
// grip point 15 px sideways and 6 px outward, and within one step the
// kinetic energy goes from 0.03 to 1e10: the fan flies off the screen.
TEST_CASE("a blade dragged by a grip near its side, pulled outward as well as round, swings without flying off",
          "[fan][rest][grip]") {
  const FanParams p = soak_sizes({1816, -84}, 5.1f);
  Fan fan(demo_catalogue(), p);
  Clock clock{fan};
  fan.resize(1920, 1080, clock.t);
  clock.run(3);
  REQUIRE(fan.at_rest());
  const auto [a, b] = fan.particles({Part::Kind::blade, 2});
  const glm::vec2 xa = fan.world().x(a), d = fan.world().x(b) - xa;
  const glm::vec2 n = glm::vec2{-d.y, d.x} / glm::length(d);
  glm::vec2 at = xa + 0.303f * d + 36.8f * n;
  REQUIRE(fan.finger_begin(1, {Part::Kind::blade, 2}, at, clock.t));
  at += glm::vec2{-0.4f, 15.7f};
  double worst = 0;
  for (int k = 0; k < 60; ++k) {
    clock.t += 12'346;
    fan.finger_move(1, at, clock.t);
    at += glm::vec2{0, 1.45f};
    worst = std::max(worst, fan.world().kinetic_energy());
  }
  INFO("peak kinetic energy " << worst);
  CHECK(worst < 1e9);  // a swing as fast as the finger's first jump: 4e7; flying off: 7e10
  CHECK(glm::length(fan.world().x(a) - xa) < 10);  // still on its rivet (a spring)
  fan.finger_end(1, at, {0, 0}, clock.t);
  clock.run(10);
  CHECK(fan.at_rest());
}

// bench-soak --seed 3: a cover dragged by its far end to the screen's edge
// leaves the rivet outside it, and table friction held it there; pushed on,
// the fan ended 560 px below the screen, all of it out of reach.
TEST_CASE("a cover let go with its rivet off the screen slides back until the rivet is on it, turned as it was",
          "[fan][rest][edge]") {
  const FanParams p = soak_sizes({900, 700}, -90);  // the cover points up
  Fan fan(demo_catalogue(), p);
  Clock clock{fan};
  fan.resize(1920, 1080, clock.t);
  clock.run(3);
  const auto [a, b] = fan.particles({Part::Kind::cover});
  glm::vec2 at = fan.world().x(a) + 0.9f * (fan.world().x(b) - fan.world().x(a));
  REQUIRE(fan.finger_begin(1, {Part::Kind::cover}, at, clock.t));
  for (int k = 0; k < 60; ++k) {  // straight down to the bottom edge
    clock.t += 8333;
    at.y = std::min(at.y + 15, 1079.0f);
    fan.finger_move(1, at, clock.t);
  }
  clock.run(0.3);
  REQUIRE(fan.world().x(a).y > 1080);  // the rivet is off the screen
  const float turned = fan.angle({Part::Kind::cover});
  fan.finger_end(1, at, {0, 0}, clock.t);
  clock.run(5);
  CHECK(fan.world().x(a).y <= 1080 - 0.5f * p.blade_width + 1);
  CHECK(fan.angle({Part::Kind::cover}) == Approx(turned).margin(0.05));
  CHECK(fan.at_rest());
}

// Bloomed sub-blades had nothing holding them on their blade: a re-orient's
// quick turn whirled them half a turn round it, and folded there they fought
// their ordering at the wrap for ever (the tour's blade then flung the whole
// fan when another was torn off).
TEST_CASE("a bloomed family turns with its blade when the fan re-orients, and folds onto it at rest", "[fan][rest]") {
  Fan fan;
  Clock c{fan};
  c.run(1);
  const Part two{Part::Kind::blade, 2};
  auto off_blade = [&](int j) {
    return wrapped_difference(fan.angle({Part::Kind::sub_blade, 2, j}), fan.angle(two)) * 180 / kPi;
  };
  fan.tap(two, c.t);
  c.run(2);
  std::vector<float> bloomed;
  for (int j = 0; j < 8; ++j) bloomed.push_back(off_blade(j));
  REQUIRE(fan.reorient(9, c.t));
  c.run(3);
  for (int j = 0; j < 8; ++j) CHECK(off_blade(j) == Approx(bloomed[j]).margin(2));
  fan.tap(two, c.t);  // fold
  c.run(2);
  CHECK(fan.at_rest());
  for (int j = 0; j < 8; ++j) CHECK(std::abs(off_blade(j)) < 1);
}

// bench-soak (seeds 6, 15, 30, ...): left in the grid with families bloomed
// there, the fan still moved a minute later (blades at 3-27 px/s): each
// bloomed sub-blade's slot spring (its bloomed angle on the blade) fought
// the grid's pull folding it onto its blade, and the two never agreed. 42 of
// the 56 visits over 40 days left moving ended so.
TEST_CASE("families bloomed in the grid lie folded on their blades and rest, and bloom when the grid is left",
          "[fan][rest][grid]") {
  Fan fan(demo_catalogue(), soak_sizes({960, 700}, -100));
  Clock clock{fan};
  fan.resize(1920, 1080, clock.t);
  clock.run(3);
  REQUIRE(fan.set_grid(true, clock.t));
  clock.run(3);
  const std::vector<int> bloomed{0, 3, 5, 7, 9};
  for (int b : bloomed) {
    fan.tap({Part::Kind::blade, b}, clock.t);
    clock.run(0.2);
  }
  clock.run(5);
  CHECK(fan.at_rest());
  auto fold_deg = [&](int b, int k) {  // a sub-blade's angle off its blade
    return std::fabs(wrapped_difference(fan.angle({Part::Kind::sub_blade, b, k}), fan.angle({Part::Kind::blade, b}))) *
           180 / kPi;
  };
  for (int b : bloomed) {
    INFO("blade " << b);
    CHECK(fan.expanded(b));  // it comes home bloomed
    for (int k = 0; k < 8; ++k) CHECK(fold_deg(b, k) < 1);
  }
  REQUIRE(fan.set_grid(false, clock.t));
  clock.run(5);
  CHECK(fan.at_rest());
  for (int b : bloomed) {
    INFO("blade " << b);
    CHECK(fold_deg(b, 7) > 60);  // fanned out on its blade again
  }
}

// bench-soak --seed 17, visit 16: a bloomed sub-blade leafed round the back
// of its rivet and let go there lay behind the one before it, where each
// gap, satisfied the wrong way round, pushed the next along as the slot
// pulled this one home: the family fought itself for minutes (sub-blades at
// 100 px/s and more). Let go tangled, it swings home on its slots.
TEST_CASE("a bloomed sub-blade leafed round the back of its rivet and let go swings home and the family rests in order",
          "[fan][rest][bloom]") {
  for (const float turn : {-200.0f, 200.0f, -300.0f}) {
    Fan fan(demo_catalogue(), soak_sizes({960, 540}, -100));
    Clock clock{fan};
    fan.resize(1920, 1080, clock.t);
    clock.run(1);
    const Part blade{Part::Kind::blade, 3}, sub{Part::Kind::sub_blade, 3, 1};
    fan.tap(blade, clock.t);
    clock.run(2);
    const auto [p, q] = fan.particles(sub);
    const glm::vec2 c = fan.world().x(p);
    const float r = 0.8f * glm::length(fan.world().x(q) - c), a0 = fan.angle(sub), turn_rad = turn * kPi / 180;
    auto at = [&](float u) { return c + r * glm::vec2{std::cos(a0 + u * turn_rad), std::sin(a0 + u * turn_rad)}; };
    REQUIRE(fan.finger_begin(1, sub, at(0), clock.t));
    for (int k = 1; k <= 180; ++k) {
      clock.t += 1000000 / 120 + 1;
      fan.finger_move(1, at(k / 180.0f), clock.t);
    }
    fan.finger_end(1, at(1), {0, 0}, clock.t);
    clock.run(6);
    INFO("turned " << turn << " degrees");
    CHECK(fan.at_rest());
    float prev = 0;
    for (int j = 0; j < 8; ++j) {
      const float off = wrapped_difference(fan.angle({Part::Kind::sub_blade, 3, j}), fan.angle(blade)) * 180 / kPi;
      INFO("sub-blade " << j << " at " << off << " degrees off its blade");
      CHECK(off > prev + 4);  // in order, a minimum gap apart
      prev = off;
    }
  }
}
