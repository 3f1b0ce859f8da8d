#include <catch2/catch.hpp>

#include <random>

#include "physics/angle.h"
#include "physics/magic.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;
using fandeck::test::add_blade;
using fandeck::test::deg;

namespace {
// A scripted scene: a fan of blades, a finger dragging one, a flick and a
// flight. Input comes as timestamped events; the world advances to each.
std::uint64_t run_scene(const std::vector<std::int64_t>& chunks_us) {
  World w;
  std::vector<test::Blade> bl;
  for (int i = 0; i < 8; ++i) bl.push_back(add_blade(w, {300, 300}, deg(15.0f * i), 180, 0, 1));
  for (int i = 0; i + 1 < 8; ++i)
    w.add(AngleRange{.p = bl[i + 1].pivot, .q = bl[i + 1].tip, .r0 = bl[i].pivot, .r1 = bl[i].tip,
                     .lo = deg(5), .hi = deg(40)}, Stiffness::settle(0.1f));
  auto loose = add_blade(w, {700, 300}, 0, 100, 1, 1);
  const Flight f = add_flight(w, loose.body);
  const ConstraintId g = add_grip(w);
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> d(-3, 3);
  grip(w, g, bl[3].pivot, bl[3].tip, w.x(bl[3].tip), w.x(bl[3].tip));
  std::size_t k = 0;
  std::int64_t t = 0;
  for (int e = 0; e < 400; ++e) {
    t += 4000;  // an event every 4 ms
    // The caller may chunk time arbitrarily between events.
    while (w.clock_us() < t) w.advance_us(std::min<std::int64_t>(chunks_us[k++ % chunks_us.size()], t - w.clock_us()));
    if (e < 200) move_grip(w, g, w.x(bl[3].tip) + glm::vec2{d(rng), 2 + d(rng)});
    if (e == 200) release_grip(w, g, {0, 900});
    if (e == 250) fly_body(w, f, {{100, 100}, deg(45)}, 0.3);
  }
  return w.hash();
}
}  // namespace

TEST_CASE("the same inputs give bit-identical positions, run to run", "[determinism]") {
  const std::uint64_t a = run_scene({4000});
  const std::uint64_t b = run_scene({4000});
  CHECK(a == b);
}

TEST_CASE("advancing in any chunks gives bit-identical state (replay at any speed)", "[determinism]") {
  const std::uint64_t whole = run_scene({4000});
  CHECK(run_scene({1000, 3000}) == whole);
  CHECK(run_scene({1, 7, 333, 2659}) == whole);
  CHECK(run_scene({16667}) == whole);
}

TEST_CASE("advance_to_us runs floor(t * hz) steps and never runs backwards", "[determinism]") {
  World w;
  CHECK(w.advance_to_us(1000000) == 120);
  CHECK(w.advance_to_us(500000) == 0);
  CHECK(w.advance_to_us(1008333) == 0);
  CHECK(w.advance_to_us(1008334) == 1);
  CHECK(w.steps() == 121);
  // A stall (or a bogus timestamp) does not make the world spiral.
  CHECK(w.advance_to_us(std::int64_t(1) << 60) == w.config().max_catch_up_steps);
}
