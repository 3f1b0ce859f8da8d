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
  float lx = 0, ly = 0;  // an inequality: no memory between iterations
  s.x[c.p] += W * glm::vec2{C.x != 0 ? row(k, C.x, W, lx, v.x) : 0, C.y != 0 ? row(k, C.y, W, ly, v.y) : 0};
}

}  // namespace fandeck
