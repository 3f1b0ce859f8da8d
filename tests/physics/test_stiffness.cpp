// A stiffness setting means the same motion at 60, 120 and 240 steps per
// second and at 4 or 16 iterations (within 10 %); the paper's raw lerp does not.
#include <catch2/catch.hpp>

#include <functional>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/magic.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;
using fandeck::test::add_blade;
using fandeck::test::blade_angle;
using fandeck::test::deg;

namespace {

struct Rate {
  int hz, iterations;
};
const Rate kRates[] = {{60, 4}, {120, 4}, {240, 4}, {60, 16}, {120, 16}, {240, 16}};

// Runs a scene for 0.6 s and returns (a) the time at which `remaining` first
// drops to 10 % (interpolated between steps) and (b) remaining at fixed times.
struct Trace {
  double t90 = -1;
  std::vector<double> at;  // remaining share at 50, 100, ..., 400 ms
};

Trace run(Rate r, const std::function<void(World&)>& build,
          const std::function<double(const World&)>& remaining) {
  WorldConfig c;
  c.step_hz = r.hz;
  c.iterations = r.iterations;
  World w(c);
  build(w);
  Trace tr;
  double prev_t = 0, prev_e = remaining(w);
  const int n = r.hz * 6 / 10;
  for (int i = 1; i <= n; ++i) {
    w.step();
    const double t = w.time(), e = remaining(w);
    if (tr.t90 < 0 && e <= 0.1) tr.t90 = prev_t + (prev_e - 0.1) / (prev_e - e) * (t - prev_t);
    if ((i * 1000) % (r.hz * 50) == 0 && (i * 1000) / r.hz <= 400) tr.at.push_back(e);
    prev_t = t;
    prev_e = e;
  }
  return tr;
}

void check_invariant(const std::vector<Trace>& traces, double expected_t90) {
  for (const Trace& t : traces) {
    INFO("t90 " << t.t90);
    REQUIRE(t.t90 > 0);
    if (expected_t90 > 0) CHECK(t.t90 == Approx(expected_t90).epsilon(0.10));
    CHECK(t.t90 == Approx(traces[0].t90).epsilon(0.10));
    REQUIRE(t.at.size() == traces[0].at.size());
    for (std::size_t k = 0; k < t.at.size(); ++k)
      CHECK(std::fabs(t.at[k] - traces[0].at[k]) <= 0.10);  // 10 % of the initial error
  }
}

}  // namespace

TEST_CASE("settle(150 ms) reaches 90 % in 150 ms at every rate and iteration count", "[stiffness]") {
  std::vector<Trace> traces;
  for (Rate r : kRates) {
    traces.push_back(run(
        r,
        [](World& w) {
          const int p = w.add_particle({0, 0}, 1);
          w.add(PointGoal{.p = p, .goal = {100, 0}}, Stiffness::settle(0.15f, 0.9f));
        },
        [](const World& w) { return (100.0 - w.x(0).x) / 100.0; }));
  }
  check_invariant(traces, 0.15);
}

TEST_CASE("a bouncy spring oscillates the same at every rate", "[stiffness]") {
  std::vector<Trace> traces;
  for (Rate r : kRates) {
    traces.push_back(run(
        r,
        [](World& w) {
          const int p = w.add_particle({0, 0}, 2);
          w.add(PointGoal{.p = p, .goal = {100, 0}}, Stiffness::spring(3, 0.3f));
        },
        [](const World& w) { return std::fabs(100.0 - w.x(0).x) / 100.0; }));
  }
  check_invariant(traces, -1);
}

TEST_CASE("a rotation spring on a rod-constrained blade is rate-invariant", "[stiffness]") {
  std::vector<Trace> traces;
  for (Rate r : kRates) {
    traces.push_back(run(
        r,
        [](World& w) {
          auto b = add_blade(w, {300, 300}, 0, 150, 0, 1);
          w.add(AngleRange{.p = b.pivot, .q = b.tip, .lo = deg(50), .hi = deg(50)},
                Stiffness::settle(0.15f));
        },
        [](const World& w) {
          return wrapped_difference(deg(50), direction_angle(w.x(1) - w.x(0))) / deg(50);
        }));
  }
  check_invariant(traces, -1);
}

TEST_CASE("a spring pulling a free two-particle body moves it the same at every rate", "[stiffness]") {
  std::vector<Trace> traces;
  for (Rate r : kRates) {
    traces.push_back(run(
        r,
        [](World& w) {
          auto b = add_blade(w, {0, 0}, 0, 80, 1, 1);
          w.add(PointGoal{.p = b.tip, .goal = {280, 0}}, Stiffness::settle(0.2f));
        },
        [](const World& w) { return (240.0 - 0.5 * (w.x(0).x + w.x(1).x)) / 200.0; }));
  }
  check_invariant(traces, -1);
}

TEST_CASE("the paper's per-iteration lerp is not rate-invariant (kept as an option)", "[stiffness]") {
  auto build = [](World& w) {
    const int p = w.add_particle({0, 0}, 1);
    w.add(PointGoal{.p = p, .goal = {100, 0}}, Stiffness::lerp(0.02f));
  };
  auto rem = [](const World& w) { return std::fabs(100.0 - w.x(0).x) / 100.0; };
  const Trace slow = run({60, 4}, build, rem);
  const Trace fast = run({240, 16}, build, rem);
  REQUIRE(slow.t90 > 0);
  REQUIRE(fast.t90 > 0);
  CHECK(slow.t90 > 1.5 * fast.t90);
}

TEST_CASE("the finger's super-strength grip trails by under a pixel at every rate and iteration count",
          "[stiffness][magic]") {
  for (Rate r : kRates) {
    WorldConfig c;
    c.step_hz = r.hz;
    c.iterations = r.iterations;
    World w(c);
    auto b = add_blade(w, {400, 400}, 0, 200, 0, 1);
    auto n = add_blade(w, {400, 400}, deg(30), 200, 0, 1);  // a neighbour the grip pushes ahead
    w.add(AngleRange{.p = n.pivot, .q = n.tip, .r0 = b.pivot, .r1 = b.tip, .lo = deg(10), .hi = deg(180)});
    const ConstraintId g = add_grip(w);
    REQUIRE(grip(w, g, b.pivot, b.tip, {550, 400}, {550, 400}));
    double worst = 0;
    const int steps = r.hz / 3;  // 1/3 s at 500 px/s round the pivot: 64 degrees
    for (int i = 1; i <= steps; ++i) {
      const glm::vec2 f = glm::vec2{400, 400} + 150.0f * unit_at(500.0f / 150 * i / r.hz);
      move_grip(w, g, f);
      w.step();
      if (i * 20 > r.hz) worst = std::max(worst, static_cast<double>(glm::length(gripped_point(w, g) - f)));
    }
    INFO(r.hz << " Hz, " << r.iterations << " iterations: lag " << worst << " px");
    CHECK(worst <= 1.0);
    CHECK(wrapped_difference(blade_angle(w, n), blade_angle(w, b)) >= deg(9.5f));
  }
}
