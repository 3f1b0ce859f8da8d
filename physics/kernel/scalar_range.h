// ScalarRange: keep a custom scalar property within [lo, hi].
#pragma once

#include "physics/constraint.h"

namespace fandeck {

struct ScalarRange {
  static constexpr const char* kName = "ScalarRange";
  std::int32_t s = 0;
  float lo = 0, hi = 1;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const ScalarRange& c, const Extent& e) {
  if (!e.scalar(c.s)) return "scalar out of range";
  if (!finite(c.lo) || !finite(c.hi)) return "range not finite";
  return nullptr;
}

template <class V>
void links(const ScalarRange& c, const Extent&, V&& v) {
  v.scalar(c.s);
}

inline void project(ScalarRange& c, const Solve& s) {
  const float W = s.sw[c.s], v = s.s[c.s];
  const float C = v < c.lo ? v - c.lo : (v > c.hi ? v - c.hi : 0);
  if (C == 0) return;
  if (!(W > 0)) {
    if (!(s.sw_own[c.s] > 0)) s.s[c.s] -= C;  // a pinned scalar is simply clamped (a sleeper stays)
    return;
  }
  float l = 0;
  s.s[c.s] += W * row(s.k[c.head.stiffness], C, W, l, v - s.sp[c.s]);
}

}  // namespace fandeck
