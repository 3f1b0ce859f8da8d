// Grab: a finger's grip. The point a + t (b - a) + offset * unit normal of
// a->b follows target. Solved where it sits in the list, usually last, so its
// super strength has the final word while everything else still acts.
#pragma once

#include <cmath>

#include "physics/constraint.h"

namespace fandeck {

struct Grab {
  static constexpr const char* kName = "Grab";
  std::int32_t a = 0, b = 0;
  float t = 0, offset = 0;
  glm::vec2 target{0, 0};
  bool hinged = false;  // a sits on a hinge: swing the segment about it, move only b
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Grab& c, const Extent& e) {
  if (!e.particle(c.a) || !e.particle(c.b)) return "particle out of range";
  if (!finite(c.t) || !finite(c.offset) || !finite(c.target)) return "grip point not finite";
  return nullptr;
}

inline void prepare(Grab& c) {
  if (c.a == c.b) c.t = 0;
}

template <class V>
void links(const Grab& c, const Extent&, V&& v) {
  v.particle(c.a), v.particle(c.b);
}

inline void project(Grab& c, const Solve& s) {
  glm::vec2* x = s.x;
  const float t = c.t, u = 1 - t;
  const float wa = c.hinged ? 0 : s.w[c.a], wb = c.b != c.a ? s.w[c.b] : 0;
  const float W = wa * u * u + wb * t * t;
  if (!(W > 1e-12f)) return;
  glm::vec2 m = u * x[c.a] + t * x[c.b];
  if (c.offset != 0) {
    const glm::vec2 d = x[c.b] - x[c.a];
    const float l2 = d.x * d.x + d.y * d.y;
    if (l2 > 1e-12f) m += (c.offset / std::sqrt(l2)) * glm::vec2{-d.y, d.x};
  }
  const glm::vec2 C = m - c.target;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  glm::vec2 v{0, 0};
  if (k.gamma != 0) v = u * (x[c.a] - s.xp[c.a]) + t * (x[c.b] - s.xp[c.b]);
  const glm::vec2 dl{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
  x[c.a] += (wa * u) * dl;
  if (c.b != c.a) x[c.b] += (wb * t) * dl;
}

}  // namespace fandeck
