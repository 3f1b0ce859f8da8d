// Drag lag, ordering under random drags and the cost of a step.
#include <chrono>
#include <random>

#include "bench/fan/rig.h"

namespace fandeck::bench {

namespace {
double now_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

// Leaf blade 5 at a steady 500 px/s: how far the blade lags the finger.
void measure_drag_and_settle(Json& out) {
  Rig rig;
  const glm::vec2 c = rig.ring();
  const float r = 270, a0 = rig.fan.angle(blade(5));
  double sum = 0, worst = 0;
  int n = 0;
  glm::vec2 last = c + r * unit_at(a0);
  rig.fan.finger_begin(1, blade(5), last, rig.t);
  for (int k = 1; k <= 48; ++k) {  // 0.4 s, 200 px of arc
    rig.t += kStep;
    const glm::vec2 f = c + r * unit_at(a0 + 500.0f / r * k / 120.0f);
    rig.fan.finger_move(1, f, rig.t);  // steps toward `last`, then aims at f
    const auto [p, q] = rig.fan.particles(blade(5));
    const float lag = segment_distance(last, rig.x(p), rig.x(q));
    if (k > 6) sum += lag, worst = std::max<double>(worst, lag), ++n;
    last = f;
  }
  rig.fan.finger_end(1, last, {0, 0}, rig.t);
  out["drag_lag_px"] = sum / n;
  out["drag_lag_max_px"] = worst;
  out["settle_s_leaf"] = rig.settle(10);
}

// 10^5 random drags of random blades, the order checked after every step.
void measure_ordering(Json& out) {
  constexpr int kDrags = 100000;
  Rig rig;
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> pick(0, rig.fan.blade_count() - 1), steps(2, 8);
  std::uniform_real_distribution<float> swing(-5, 5);
  const glm::vec2 c = rig.ring();
  long violations = 0, checks = 0;
  float min_rel = 1e9f;
  const double t0 = now_us();
  for (int d = 0; d < kDrags; ++d) {
    const int b = pick(rng), n = steps(rng);
    const float da = deg(swing(rng)), a0 = rig.fan.angle(blade(b));
    rig.fan.finger_begin(1, blade(b), c + 270.0f * unit_at(a0), rig.t);
    for (int k = 1; k <= n; ++k) {
      rig.t += kStep;
      rig.fan.finger_move(1, c + 270.0f * unit_at(a0 + da * k), rig.t);
      for (int i = 1; i < rig.fan.blade_count(); ++i) {
        const float r = wrapped_difference(rig.fan.angle(blade(i)), rig.fan.angle(blade(i - 1)));
        min_rel = std::min(min_rel, r);
        violations += r < deg(-0.5f);
        ++checks;
      }
    }
    rig.fan.finger_end(1, c + 270.0f * unit_at(a0 + da * n), {0, 0}, rig.t);
  }
  out["random_drags"] = kDrags;
  out["ordering_checks"] = checks;
  out["ordering_violations"] = violations;  // a blade past its neighbour by > 0.5 degree
  out["ordering_min_neighbour_deg"] = to_deg(min_rel);
  out["random_drag_wall_s"] = (now_us() - t0) / 1e6;
  out["finite"] = rig.fan.world().all_finite();
}

// Step cost of the default fan: idle (resting) and while a finger leafs a blade.
void measure_step_cost(Json& out) {
  Rig rig;
  const glm::vec2 c = rig.ring();
  double best_drag = 1e300, best_idle = 1e300;
  for (int r = 0; r < 3; ++r) {
    const float a0 = rig.fan.angle(blade(4));
    rig.fan.finger_begin(1, blade(4), c + 270.0f * unit_at(a0), rig.t);
    const int steps = 600;
    const double t0 = now_us();
    for (int k = 1; k <= steps; ++k) {
      rig.t += kStep;
      rig.fan.finger_move(1, c + 270.0f * unit_at(a0 + deg(20) * std::sin(k * 0.05f)), rig.t);
    }
    best_drag = std::min(best_drag, (now_us() - t0) / steps);
    rig.fan.finger_end(1, c + 270.0f * unit_at(a0), {0, 0}, rig.t);
    rig.run(3);
    const double t1 = now_us();
    for (int k = 0; k < steps; ++k) rig.step();
    best_idle = std::min(best_idle, (now_us() - t1) / steps);
  }
  out["us_per_step"] = best_drag;
  out["us_per_step_idle"] = best_idle;
  out["particles"] = rig.fan.world().particle_count();
  out["constraints"] = rig.fan.world().constraint_count();
}

}  // namespace fandeck::bench
