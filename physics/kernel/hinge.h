// Hinge: particle p sits on particle a (a blade's pivot on its rivet), held
// with the record's stiffness, and breaks when pulled further apart than
// break_px (0: never). A broken hinge disables itself; whoever owns it reads
// that as "detached" and re-enables it to re-attach. The paper's detach: a
// constraint that breaks by distance, so the rivet feels only the hinge's
// pull up to the break (a small jerk), never the whole tug.
#pragma once

#include "physics/kernel/pivot.h"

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
  const glm::vec2 C = s.x[c.p] - s.x[c.a];
  const float d2 = C.x * C.x + C.y * C.y;
  if (d2 <= s.slop * s.slop) return;
  if (c.break_px > 0 && d2 > c.break_px * c.break_px) {
    c.head.enabled = false;  // torn off: the owner sees it and lets go
    return;
  }
  pin_point(c.head, s, c.p, c.a, c.a, 0, C);
}

}  // namespace fandeck
