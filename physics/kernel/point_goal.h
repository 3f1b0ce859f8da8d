// PointGoal: pull particle p toward a goal point.
#pragma once

#include "physics/constraint.h"

namespace fandeck {

struct PointGoal {
  static constexpr const char* kName = "PointGoal";
  std::int32_t p = 0;
  glm::vec2 goal{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const PointGoal& c, const Extent& e) {
  if (!e.particle(c.p)) return "particle out of range";
  if (!finite(c.goal)) return "goal not finite";
  return nullptr;
}

template <class V>
void links(const PointGoal& c, const Extent&, V&& v) {
  v.particle(c.p);
}

inline void project(PointGoal& c, const Solve& s) {
  const float W = s.w[c.p];
  if (!(W > 0)) return;
  const glm::vec2 C = s.x[c.p] - c.goal, v = s.x[c.p] - s.xp[c.p];
  if (C.x * C.x + C.y * C.y <= s.slop * s.slop) return;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  s.x[c.p] += W * glm::vec2{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
}

}  // namespace fandeck
