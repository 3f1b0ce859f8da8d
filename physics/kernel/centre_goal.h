// CentreGoal: move a body's centre (mass-weighted, free particles) toward a goal.
#pragma once

#include "physics/constraint.h"

namespace fandeck {

struct CentreGoal {
  static constexpr const char* kName = "CentreGoal";
  std::int32_t body = 0;
  glm::vec2 goal{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const CentreGoal& c, const Extent& e) {
  if (!e.has_body(c.body)) return "body out of range";
  if (!finite(c.goal)) return "goal not finite";
  return nullptr;
}

template <class V>
void links(const CentreGoal& c, const Extent& e, V&& v) {
  const Body& B = e.body[c.body];
  for (int j = B.first; j < B.first + B.count; ++j) v.particle(j);
}

inline void project(CentreGoal& c, const Solve& s) {
  const Body& B = s.bodies[c.body];
  glm::vec2 sum{0, 0}, vel{0, 0};
  float M = 0;
  for (int j = B.first; j < B.first + B.count; ++j) {
    if (!(s.w[j] > 0)) continue;
    const float m = 1 / s.w[j];
    sum += m * s.x[j];
    vel += m * (s.x[j] - s.xp[j]);
    M += m;
  }
  if (!(M > 0)) return;
  const glm::vec2 C = sum / M - c.goal, v = vel / M;
  if (C.x * C.x + C.y * C.y <= s.slop * s.slop) return;
  const float W = 1 / M;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  const glm::vec2 shift = W * glm::vec2{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
  for (int j = B.first; j < B.first + B.count; ++j)
    if (s.w[j] > 0) s.x[j] += shift;
}

}  // namespace fandeck
