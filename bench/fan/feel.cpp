// The paper's design sliders, weak against strong: how much a locked fan's
// blades jiggle while it is moved, how far a re-orientation and a flight
// into the grid overshoot. And whether a leafed blade stays where it is let go.
#include <cmath>
#include <vector>

#include "bench/fan/rig.h"

namespace fandeck::bench {

namespace {

constexpr float kWeak = 0.3f, kStrong = 0.95f;

// Leafs blade `b` by `by_deg` along its arc in 0.4 s, holds it still 0.2 s.
// The finger (1) stays down; returns where it is.
glm::vec2 leaf(Rig& rig, int b, float by_deg) {
  const glm::vec2 c = rig.ring();
  const float r = 0.9f * glm::length(rig.on(blade(b), 1) - c), a0 = rig.fan.angle(blade(b));
  auto path = [&](glm::vec2, int k) {
    return c + r * unit_at(a0 + deg(by_deg) * std::min(1.0f, static_cast<float>(k) / 48));
  };
  rig.drag(1, blade(b), 0.9f, 72, path, {0, 0}, false);
  return path({}, 72);
}

// Peak deviation (degrees) of any blade's angle to the cover from its
// locked value while two fingers on the cover drag the locked fan 160 px
// and turn it 20 degrees in 1 s, then hold it still 1.5 s; and what is
// left of it at the end.
std::pair<float, float> lock_jiggle(float strength) {
  FanParams p;
  p.lock_strength = strength;
  Rig rig(p);
  rig.fan.finger_end(1, leaf(rig, 4, 5), {0, 0}, rig.t);  // a grouping for the lock to keep
  rig.settle(5);
  const glm::vec2 a = rig.on(kCover, 0.45f), b = rig.on(kCover, 0.85f), mid = 0.5f * (a + b);
  rig.fan.set_lock(true, rig.t);
  rig.fan.finger_begin(2, kCover, a, rig.t);
  rig.fan.finger_begin(3, kCover, b, rig.t);
  std::vector<float> locked(rig.fan.blade_count());
  for (int i = 0; i < rig.fan.blade_count(); ++i) locked[i] = rig.relative(i);
  float peak = 0, left = 0;
  auto turned = [&](glm::vec2 q, float u) { return mid + glm::vec2{150, -50} * u + rotate(q - mid, deg(20) * u); };
  for (int k = 1; k <= 300; ++k) {
    const float u = std::min(1.0f, static_cast<float>(k) / 120);
    rig.t += kStep;
    rig.fan.finger_move(2, turned(a, u), rig.t);
    rig.fan.finger_move(3, turned(b, u), rig.t);
    left = 0;
    for (int i = 0; i < rig.fan.blade_count(); ++i)
      left = std::max(left, std::abs(to_deg(wrapped_difference(rig.relative(i), locked[i]))));
    peak = std::max(peak, left);
  }
  return {peak, left};
}

// Overshoot (degrees) of the double-tapped blade past where it comes to rest.
float reorient_overshoot(float strength) {
  FanParams p;
  p.reorient_strength = strength;
  Rig rig(p);
  const float a0 = rig.fan.angle(blade(2));
  std::vector<float> track;
  rig.fan.reorient(2, rig.t);
  rig.settle(8, [&] { track.push_back(rig.fan.angle(blade(2))); });
  const float end = rig.fan.angle(blade(2)), way = wrapped_difference(end, a0) >= 0 ? 1.0f : -1.0f;
  float over = 0;
  for (float a : track) over = std::max(over, way * to_deg(wrapped_difference(a, end)));
  return over;
}

// Overshoot (px) of any blade's centre past its grid cell, along its flight.
float grid_overshoot(float strength) {
  FanParams p;
  p.grid_strength = strength;
  Rig rig(p);
  const int n = rig.fan.blade_count();
  auto centre = [&](int i) { return rig.on(blade(i), 0.5f); };
  std::vector<glm::vec2> start(n);
  std::vector<std::vector<glm::vec2>> track(n);
  for (int i = 0; i < n; ++i) start[i] = centre(i);
  rig.fan.set_grid(true, rig.t);
  rig.settle(8, [&] {
    for (int i = 0; i < n; ++i) track[i].push_back(centre(i));
  });
  float over = 0;
  for (int i = 0; i < n; ++i) {
    const glm::vec2 end = centre(i), flight = end - start[i];
    if (glm::length(flight) < 1) continue;
    const glm::vec2 way = glm::normalize(flight);
    for (glm::vec2 q : track[i]) over = std::max(over, glm::dot(q - end, way));
  }
  return over;
}

}  // namespace

void measure_lock(Json& out) {
  const auto [weak, weak_left] = lock_jiggle(kWeak);
  const auto [strong, strong_left] = lock_jiggle(kStrong);
  out["lock_strength_weak_strong"] = {kWeak, kStrong};
  out["lock_jiggle_deg_weak"] = weak;
  out["lock_jiggle_deg_strong"] = strong;
  out["lock_residual_deg_weak"] = weak_left;  // after 1.5 s held still
  out["lock_residual_deg_strong"] = strong_left;
}

void measure_reorient(Json& out) {
  out["reorient_overshoot_deg_weak"] = reorient_overshoot(kWeak);
  out["reorient_overshoot_deg_strong"] = reorient_overshoot(kStrong);
}

void measure_grid(Json& out) {
  out["grid_overshoot_px_weak"] = grid_overshoot(kWeak);
  out["grid_overshoot_px_strong"] = grid_overshoot(kStrong);
}

// Leaf a blade 4 degrees either way and let go: how far it moves after.
void measure_grouping(Json& out) {
  float worst = 0;
  for (int b : {3, 6, 8})
    for (float by : {-4.0f, 4.0f}) {
      Rig rig;
      const glm::vec2 finger = leaf(rig, b, by);
      const float released = rig.relative(b);
      rig.fan.finger_end(1, finger, {0, 0}, rig.t);
      rig.settle(6);
      worst = std::max(worst, std::abs(to_deg(wrapped_difference(rig.relative(b), released))));
    }
  out["group_hold_error_deg"] = worst;
}

}  // namespace fandeck::bench
