// Hinge: particle p sits on particle a (a blade's pivot on its rivet), held
// with the record's stiffness, and breaks when pulled further apart than
// break_px (0: never). A broken hinge disables itself; whoever owns it reads
// that as "detached" and re-enables it to re-attach. The paper's detach: a
// constraint that breaks by distance, so the rivet feels only the hinge's
// pull up to the break (a small jerk), never the whole tug.
#pragma once

#include "physics/constraint.h"

namespace fandeck {

struct Hinge {
  static constexpr const char* kName = "Hinge";
  std::int32_t p = 0, a = 0;
  float break_px = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Hinge& c, const Extent& e) {
  if (!e.particle(c.p) || !e.particle(c.a)) return "particle out of range";
  if (!finite(c.break_px) || c.break_px < 0) return "break distance not a finite length";
  return nullptr;
}

template <class V>
void links(const Hinge& c, const Extent&, V&& v) {
  v.particle(c.p), v.particle(c.a);
}

inline void project(Hinge& c, const Solve& s) {
  glm::vec2* x = s.x;
  const glm::vec2 C = x[c.p] - x[c.a];
  const float d2 = C.x * C.x + C.y * C.y;
  if (d2 <= s.slop * s.slop) return;
  if (c.break_px > 0 && d2 > c.break_px * c.break_px) {
    c.head.enabled = false;  // torn off: the owner sees it and lets go
    return;
  }
  const float wp = s.w[c.p], wa = s.w[c.a], W = wp + wa;
  if (!(W > 0)) return;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  glm::vec2 dC{0, 0};
  if (k.gamma != 0) dC = (x[c.p] - s.xp[c.p]) - (x[c.a] - s.xp[c.a]);
  const glm::vec2 dl{row(k, C.x, W, c.head.lambda, dC.x), row(k, C.y, W, c.head.lambda_y, dC.y)};
  x[c.p] += wp * dl;
  x[c.a] -= wa * dl;
}

}  // namespace fandeck
