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

// The two rows that put p on the point (1 - t) x_a + t x_b, off by C now:
// shared by the pivot and the hinge (b == a, t == 0: on particle a).
inline void pin_point(ConstraintHead& h, const Solve& s, std::int32_t p, std::int32_t a, std::int32_t b, float t,
                      glm::vec2 C) {
  glm::vec2* x = s.x;
  const glm::vec2* xp = s.xp;
  const float* w = s.w;
  const float u = 1 - t;
  const float W = w[p] + w[a] * u * u + w[b] * t * t;
  if (!(W > 0)) return;
  const StiffnessCoeffs& k = s.k[h.stiffness];
  glm::vec2 dC{0, 0};
  if (k.gamma != 0) dC = (x[p] - xp[p]) - u * (x[a] - xp[a]) - t * (x[b] - xp[b]);
  const glm::vec2 dl = row2(k, C, W, h.lambda, h.lambda_y, dC);
  x[p] += w[p] * dl;
  x[a] -= (w[a] * u) * dl;
  if (b != a) x[b] -= (w[b] * t) * dl;
}

inline void project(Pivot& c, const Solve& s) {
  const float t = c.t, u = 1 - t;
  const glm::vec2 C = s.x[c.p] - (u * s.x[c.a] + t * s.x[c.b]);
  if (C.x * C.x + C.y * C.y <= s.slop * s.slop) return;
  pin_point(c.head, s, c.p, c.a, c.b, t, C);
}

}  // namespace fandeck
