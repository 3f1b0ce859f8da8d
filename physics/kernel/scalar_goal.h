// ScalarGoal: pull a custom scalar property (the fan's open state) toward a goal.
#pragma once

#include <cmath>

#include "physics/constraint.h"

namespace fandeck {

struct ScalarGoal {
  static constexpr const char* kName = "ScalarGoal";
  std::int32_t s = 0;
  float goal = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const ScalarGoal& c, const Extent& e) {
  if (!e.scalar(c.s)) return "scalar out of range";
  if (!finite(c.goal)) return "goal not finite";
  return nullptr;
}

template <class V>
void links(const ScalarGoal& c, const Extent&, V&& v) {
  v.scalar(c.s);
}

inline void project(ScalarGoal& c, const Solve& s) {
  const float W = s.sw[c.s];
  if (!(W > 0) || std::fabs(s.s[c.s] - c.goal) <= 1e-6f) return;
  s.s[c.s] += W * row(s.k[c.head.stiffness], s.s[c.s] - c.goal, W, c.head.lambda, s.s[c.s] - s.sp[c.s]);
}

}  // namespace fandeck
