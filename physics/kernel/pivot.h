// Pivot: particle p sits on the point a + t (b - a) of another body (t = 0
// with a == b: on particle a). A blade's hinge on its ring.
#pragma once

#include "physics/constraint.h"

namespace fandeck {

struct Pivot {
  static constexpr const char* kName = "Pivot";
  std::int32_t p = 0, a = 0, b = 0;
  float t = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Pivot& c, const Extent& e) {
  if (!e.particle(c.p) || !e.particle(c.a) || !e.particle(c.b)) return "particle out of range";
  if (!finite(c.t)) return "share t not finite";
  return nullptr;
}

inline void prepare(Pivot& c) {
  if (c.a == c.b) c.t = 0;
}

template <class V>
void links(const Pivot& c, const Extent&, V&& v) {
  v.particle(c.p), v.particle(c.a), v.particle(c.b);
}

inline void project(Pivot& c, const Solve& s) {
  glm::vec2* x = s.x;
  const glm::vec2* xp = s.xp;
  const float* w = s.w;
  const float t = c.t, u = 1 - t;
  const glm::vec2 C = x[c.p] - (u * x[c.a] + t * x[c.b]);
  if (C.x * C.x + C.y * C.y <= s.slop * s.slop) return;
  const float W = w[c.p] + w[c.a] * u * u + w[c.b] * t * t;
  if (!(W > 0)) return;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  glm::vec2 dC{0, 0};
  if (k.gamma != 0) dC = (x[c.p] - xp[c.p]) - u * (x[c.a] - xp[c.a]) - t * (x[c.b] - xp[c.b]);
  const glm::vec2 dl{row(k, C.x, W, c.head.lambda, dC.x), row(k, C.y, W, c.head.lambda_y, dC.y)};
  x[c.p] += w[c.p] * dl;
  x[c.a] -= (w[c.a] * u) * dl;
  if (c.b != c.a) x[c.b] -= (w[c.b] * t) * dl;
}

}  // namespace fandeck
