#include <catch2/catch.hpp>

#include <cmath>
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

// A fan-shaped web in creation order: blades hinged on a hub (a chain
// through it), sub-blades pinned along each blade with a slot spring each
// (alternating runs of one record), ordering with shock between blades, a
// finger sweeping one blade and a flick.
std::uint64_t web_scene(int steps) {
  WorldConfig c;
  c.iterations = 8;
  World w(c);
  const int hub = w.add_particle({400, 400}, 0.005f);
  std::vector<int> pivot, tip;
  for (int i = 0; i < 6; ++i) {
    const glm::vec2 u = unit_at(0.3f * static_cast<float>(i));
    pivot.push_back(w.add_particle(glm::vec2{400, 400} + 2.0f * u, 1));
    tip.push_back(w.add_particle(glm::vec2{400, 400} + 200.0f * u, 1));
    w.add(Distance{.a = pivot[i], .b = tip[i], .rest = 198});
  }
  for (int i = 0; i < 6; ++i) w.add(Hinge{.p = pivot[i], .a = hub}, Stiffness::spring(30));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 3; ++j) {
      const glm::vec2 on = w.x(tip[i]);
      const int q = w.add_particle(on, 2), r = w.add_particle(on + glm::vec2{60, 10.0f * j}, 2);
      w.add(Distance{.a = q, .b = r, .rest = 61});
      w.add(Pivot{.p = q, .a = pivot[i], .b = tip[i], .t = 1});
      w.add(AngleRange{.p = q, .q = r, .r0 = pivot[i], .r1 = tip[i], .lo = 0.2f * j, .hi = 0.2f * j, .hinged = true},
            Stiffness::spring(3, 0.6f));
    }
  for (int i = 0; i + 1 < 6; ++i)
    w.add(AngleRange{.p = pivot[i + 1], .q = tip[i + 1], .r0 = pivot[i], .r1 = tip[i], .lo = 0.1f, .hi = kPi,
                     .shock = true, .hinged = true});
  const ConstraintId g = add_grip(w);
  grip(w, g, pivot[2], tip[2], w.x(tip[2]), w.x(tip[2]), true);
  const glm::vec2 at = w.x(tip[2]);
  for (int k = 0; k < steps; ++k) {
    if (k < steps / 2) move_grip(w, g, at + glm::vec2{40 * std::sin(0.05f * k), 40 * std::sin(0.03f * k)});
    if (k == steps / 2) release_grip(w, g, {300, -200});
    w.step();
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

// The bits of the engine as it solved in plain creation order (main at
// fe42485, before the levelled schedule across runs; x86-64, glibc's libm):
// reordering independent records, batching them by kind or packing divisions
// must not change a single bit. A change that means to change the physics
// updates this value and says why.
TEST_CASE("the levelled solve order gives the bits of plain creation order", "[determinism]") {
  CHECK(web_scene(600) == 0xd9590bc49714dc9aull);
}
