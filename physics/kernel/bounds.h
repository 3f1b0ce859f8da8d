// Bounds: particle p stays inside the box [lo, hi] (Jakobsen's world box).
#pragma once

#include <glm/common.hpp>

#include "physics/constraint.h"

namespace fandeck {

struct Bounds {
  static constexpr const char* kName = "Bounds";
  std::int32_t p = 0;
  glm::vec2 lo{0, 0}, hi{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Bounds& c, const Extent& e) {
  if (!e.particle(c.p)) return "particle out of range";
  if (!finite(c.lo) || !finite(c.hi)) return "box not finite";
  return nullptr;
}

template <class V>
void links(const Bounds& c, const Extent&, V&& v) {
  v.particle(c.p);
}

inline void project(Bounds& c, const Solve& s) {
  const glm::vec2 p = s.x[c.p];
  const glm::vec2 C = p - glm::clamp(p, c.lo, c.hi);
  if (C.x == 0 && C.y == 0) return;
  const float W = s.w[c.p];
  if (!(W > 0)) return;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  const glm::vec2 v = p - s.xp[c.p];
  // A spring keeps its multiplier through the substep's iterations, as every
  // other row does: rebuilt from 0 each iteration, the rows drove the
  // particle until C + gamma v = 0, a speed of the whole penetration over
  // gamma steps (a blade 500 px off screen came back at 20000 px/s, crossed
  // the screen and was fired back from the other edge, and so on). An
  // inequality only pushes: a multiplier left from the other side is dropped.
  auto axis = [&](float e, float& lambda, float ve) {
    if (e == 0) return 0.0f;
    if (lambda * e > 0) lambda = 0;
    return row(k, e, W, lambda, ve);
  };
  s.x[c.p] += W * glm::vec2{axis(C.x, c.head.lambda, v.x), axis(C.y, c.head.lambda_y, v.y)};
}

}  // namespace fandeck
