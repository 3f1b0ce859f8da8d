// Small scenes shared by the physics tests.
#pragma once

#include <cmath>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/angle.h"
#include "physics/world.h"

namespace fandeck::test {

inline float deg(float d) { return d * kPi / 180; }

// A blade: pivot particle and tip particle as one body, a rod between them.
struct Blade {
  int body, pivot, tip;
  ConstraintId rod;
};

inline Blade add_blade(World& w, glm::vec2 pivot, float angle, float length, float w_pivot,
                       float w_tip) {
  const glm::vec2 xs[2] = {pivot, pivot + length * unit_at(angle)};
  const float ws[2] = {w_pivot, w_tip};
  const int b = w.add_body(xs, ws);
  const int p = w.body(b).first;
  Blade bl{b, p, p + 1, {}};
  bl.rod = w.add(Distance{.a = p, .b = p + 1, .rest = length});
  return bl;
}

inline float blade_angle(const World& w, const Blade& b) {
  return direction_angle(w.x(b.tip) - w.x(b.pivot));
}

}  // namespace fandeck::test
