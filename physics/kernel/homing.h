// Homing: telekinesis by a deadline from a moving start (the paper's
// "increasingly strong springs"). Each substep the particle's predicted
// position, momentum included, is drawn toward the goal by a share that
// grows from 0 to 1 between substeps k0 and k1: a thrown body first keeps
// flying the way it was thrown, then bends into the goal and arrives there
// at rest exactly at k1. After k1 it holds the goal until disabled.
#pragma once

#include <algorithm>
#include <cstdint>

#include "physics/kernel/deadline.h"

namespace fandeck {

struct Homing {
  static constexpr const char* kName = "Homing";
  static constexpr bool kOncePerSubstep = true;  // it shapes the substep's motion
  std::int32_t p = 0;
  glm::vec2 goal{0, 0};
  std::int64_t k0 = 0, k1 = 0;  // substeps: start and arrival
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Homing& c, const Extent& e) { return check_deadline(c, e); }

template <class V>
void links(const Homing& c, const Extent&, V&& v) {
  v.particle(c.p);
}

// The share of the distance still allowed at progress u: 1 at the start,
// 0 at the deadline, flat at both ends (no jolt at the start, none at arrival).
inline double homing_room(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return 1 - u * u * u * (10 - 15 * u + 6 * u * u);
}

inline void project(Homing& c, const Solve& s) {
  double u0 = 0, u1 = 0;
  if (!deadline_leg(c, s, u0, u1)) return;
  const double r0 = homing_room(u0), r1 = homing_room(u1);
  const float f = r0 > 1e-9 ? static_cast<float>(1 - r1 / r0) : 1.0f;
  s.x[c.p] += f * (c.goal - s.x[c.p]);
}

}  // namespace fandeck
