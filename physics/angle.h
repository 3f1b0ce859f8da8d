// Angles without surprises: differences are always wrapped into (-pi, pi], so
// 10 degrees and 350 degrees are 20 degrees apart, never 340.
#pragma once

#include <cmath>

#include <glm/vec2.hpp>

#include "physics/maths.h"

namespace fandeck {

// a - b wrapped into (-pi, pi].
inline float wrapped_difference(float a, float b) {
  float d = std::remainder(a - b, kTwoPi);  // [-pi, pi]
  if (d <= -kPi) d += kTwoPi;
  return d;
}

inline float wrap_angle(float a) { return wrapped_difference(a, 0.0f); }

// Direction of v, radians, 0 = +x; positive is clockwise on a y-down screen.
inline float direction_angle(glm::vec2 v) { return std::atan2(v.y, v.x); }

inline glm::vec2 unit_at(float angle) { return {std::cos(angle), std::sin(angle)}; }

inline float cross(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// Perpendicular: the direction in which the angle of v grows.
inline glm::vec2 perp(glm::vec2 v) { return {-v.y, v.x}; }

// Distance from p to segment a->b; *t receives the share along it (clamped).
inline float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b, float* t = nullptr) {
  const glm::vec2 d = b - a;
  const float l2 = d.x * d.x + d.y * d.y;
  const float u = l2 > 0 ? std::fmax(0.0f, std::fmin(1.0f, ((p.x - a.x) * d.x + (p.y - a.y) * d.y) / l2)) : 0.0f;
  if (t) *t = u;
  return std::hypot(p.x - a.x - u * d.x, p.y - a.y - u * d.y);
}

// A monotone stand-in for the angle whose sine and cosine are (s, c), range
// (-3, 3]: sin for |angle| <= 90 degrees, then 2 - cos. The solver compares and
// corrects with it so its inner loop needs no trigonometry; it never
// overestimates an angle change, so corrections never overshoot.
inline float pseudo_angle(float s, float c) {
  if (c >= 0) return s;
  return s >= 0 ? 2 - c : c - 2;
}

inline float pseudo_of(float angle) {
  return pseudo_angle(std::sin(angle), std::cos(angle));
}

}  // namespace fandeck
