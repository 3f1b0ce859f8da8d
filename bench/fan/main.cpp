// bench-fan: the default fan's figures, each named with its unit. Simulated
// fingers go through the intent API with microsecond timestamps, one event
// per step, as the daemon's gesture binding would.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

using namespace fandeck;

namespace {
constexpr std::int64_t kStep = 1000000 / 120 + 1;
float deg(float d) { return d * kPi / 180; }

struct Table {
  Fan fan;
  std::int64_t t = 0;
  glm::vec2 x(int p) const { return fan.world().x(p); }
  glm::vec2 ring() const { return x(fan.particles({Part::Kind::cover})[0]); }
  glm::vec2 on(Part part, float u) const {
    const auto [p, q] = fan.particles(part);
    return x(p) + u * (x(q) - x(p));
  }
  float rel(int i) const {
    const Part prev = i == 0 ? Part{Part::Kind::cover} : Part{Part::Kind::blade, i - 1};
    return wrapped_difference(fan.angle({Part::Kind::blade, i}), fan.angle(prev));
  }
  void run(double s) { fan.advance_to(t += static_cast<std::int64_t>(s * 1e6)); }
};

double now_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

int main() {
  nlohmann::json out;
  const FanParams params;
  out["fan"] = {{"categories", 12}, {"sub_blades_per_category", 8}, {"step_hz", params.world.step_hz},
                {"substeps", params.world.substeps}, {"iterations", params.world.iterations}};

  // Drag lag: leaf blade 5 at a steady 500 px/s; lag after each step.
  {
    Table tb;
    tb.run(0.5);
    const glm::vec2 c = tb.ring();
    const float r = 270, a0 = tb.fan.angle({Part::Kind::blade, 5});
    double sum = 0, worst = 0;
    int n = 0;
    glm::vec2 last = c + r * unit_at(a0);
    tb.fan.finger_begin(1, {Part::Kind::blade, 5}, last, tb.t);
    for (int k = 1; k <= 48; ++k) {  // 0.4 s, 200 px of arc
      tb.t += kStep;
      const glm::vec2 f = c + r * unit_at(a0 + 500.0f / r * k / 120.0f);
      tb.fan.finger_move(1, f, tb.t);  // steps toward `last`, then aims at f
      const auto [p, q] = tb.fan.particles({Part::Kind::blade, 5});
      const float lag = segment_distance(last, tb.x(p), tb.x(q));
      if (k > 6) sum += lag, worst = std::max<double>(worst, lag), ++n;
      last = f;
    }
    tb.fan.finger_end(1, last, {0, 0}, tb.t);
    const double released = tb.t;
    do tb.run(1.0 / 120); while (!tb.fan.at_rest() && tb.t - released < 10e6);
    out["drag_lag_px"] = sum / n;
    out["drag_lag_max_px"] = worst;
    out["settle_after_leaf_ms"] = (tb.t - released) / 1000.0;
    const double tapped = tb.t;
    tb.fan.tap({Part::Kind::cover}, tb.t);
    do tb.run(1.0 / 120); while (!tb.fan.at_rest() && tb.t - tapped < 10e6);
    out["settle_after_close_ms"] = (tb.t - tapped) / 1000.0;
    const double reopened = tb.t;
    tb.fan.tap({Part::Kind::cover}, tb.t);
    do tb.run(1.0 / 120); while (!tb.fan.at_rest() && tb.t - reopened < 10e6);
    out["settle_after_open_ms"] = (tb.t - reopened) / 1000.0;
  }

  // Ordering: 10^5 random drags of random blades, checked after every step.
  {
    Table tb;
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> pick(0, 11), steps(2, 8);
    std::uniform_real_distribution<float> swing(-5, 5);
    const glm::vec2 c = tb.ring();
    long violations = 0, checks = 0;
    float min_rel = 1e9f;
    const double t0 = now_us();
    for (int d = 0; d < 100000; ++d) {
      const int b = pick(rng), n = steps(rng);
      const float da = deg(swing(rng)), a0 = tb.fan.angle({Part::Kind::blade, b});
      tb.fan.finger_begin(1, {Part::Kind::blade, b}, c + 270.0f * unit_at(a0), tb.t);
      for (int k = 1; k <= n; ++k) {
        tb.t += kStep;
        tb.fan.finger_move(1, c + 270.0f * unit_at(a0 + da * k), tb.t);
        for (int i = 1; i < 12; ++i) {
          const float r = tb.rel(i);
          min_rel = std::min(min_rel, r);
          violations += r < deg(-0.5f);
          ++checks;
        }
      }
      tb.fan.finger_end(1, c + 270.0f * unit_at(a0 + da * n), {0, 0}, tb.t);
    }
    out["random_drags"] = 100000;
    out["ordering_checks"] = checks;
    out["ordering_violations"] = violations;  // a blade past its neighbour by > 0.5 degree
    out["ordering_min_neighbour_deg"] = min_rel * 180 / kPi;
    out["random_drag_wall_s"] = (now_us() - t0) / 1e6;
    out["finite"] = tb.fan.world().all_finite();
  }

  // Lucky shot: tear blade 6 off, carry it away, flick it back at an aim.
  auto shot = [](float aim_deg, float speed) {
    Table tb;
    tb.run(0.3);
    const Part six{Part::Kind::blade, 6};
    tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t);
    const glm::vec2 g = tb.on(six, 0.9f), out = glm::normalize(g - tb.ring());
    tb.fan.finger_begin(1, six, g, tb.t);
    for (int k = 1; k <= 60; ++k) {
      tb.t += kStep;
      tb.fan.finger_move(1, g + 8.0f * k * out, tb.t);
    }
    tb.fan.finger_end(9, tb.on({Part::Kind::cover}, 0.5f), {0, 0}, tb.t);
    if (tb.fan.attached(6)) return -1;  // did not tear off
    const glm::vec2 hinge = tb.x(tb.fan.particles(six)[0]);
    const float toward = direction_angle(tb.ring() - hinge) + deg(aim_deg);
    tb.t += kStep;
    tb.fan.finger_end(1, tb.on(six, 0.9f), speed * unit_at(toward), tb.t);
    tb.run(1.5);
    return tb.fan.attached(6) ? 1 : 0;
  };
  {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> inside(-18, 18), outside(25, 70), speed(800, 2000), sign(-1, 1);
    int in = 0, outc = 0, n = 100;
    for (int i = 0; i < n; ++i) in += shot(inside(rng), speed(rng)) == 1;
    for (int i = 0; i < n; ++i) outc += shot((sign(rng) < 0 ? -1 : 1) * outside(rng), speed(rng)) == 1;
    out["lucky_shot_aim_cone_deg"] = params.aim.half_angle * 180 / kPi;
    out["lucky_shot_capture_inside_pct"] = 100.0 * in / n;
    out["lucky_shot_capture_outside_pct"] = 100.0 * outc / n;
  }

  // Step cost of the default fan: idle (resting) and while a finger leafs a blade.
  {
    Table tb;
    const glm::vec2 c = tb.ring();
    tb.run(0.5);  // first steps untimed
    double best_drag = 1e300, best_idle = 1e300;
    for (int r = 0; r < 3; ++r) {
      const float a0 = tb.fan.angle({Part::Kind::blade, 4});
      tb.fan.finger_begin(1, {Part::Kind::blade, 4}, c + 270.0f * unit_at(a0), tb.t);
      const int steps = 600;
      const double t0 = now_us();
      for (int k = 1; k <= steps; ++k) {
        tb.t += kStep;
        tb.fan.finger_move(1, c + 270.0f * unit_at(a0 + deg(20) * std::sin(k * 0.05f)), tb.t);
      }
      best_drag = std::min(best_drag, (now_us() - t0) / steps);
      tb.fan.finger_end(1, c + 270.0f * unit_at(a0), {0, 0}, tb.t);
      tb.run(3);
      const double t1 = now_us();
      for (int k = 0; k < steps; ++k) tb.run(1.0 / 120);
      best_idle = std::min(best_idle, (now_us() - t1) / steps);
    }
    out["us_per_step"] = best_drag;
    out["us_per_step_idle"] = best_idle;
    out["particles"] = tb.fan.world().particle_count();
    out["constraints"] = tb.fan.world().constraint_count();
  }
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
