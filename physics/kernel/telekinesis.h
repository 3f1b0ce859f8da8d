// Telekinesis: particle p arrives at goal exactly at substep k1, on an
// ease-in-out path replanned every substep from where it actually is, so
// constraints solved after it (collisions) still push it around. After k1 it
// holds the goal until disabled. Applied once per substep. World::fly() sets
// the clock; it counts substeps, not seconds, so a flight is the same
// whenever it starts.
#pragma once

#include <algorithm>
#include <cstdint>

#include "physics/kernel/deadline.h"

namespace fandeck {

struct Telekinesis {
  static constexpr const char* kName = "Telekinesis";
  static constexpr bool kOncePerSubstep = true;  // it plans the substep's motion
  std::int32_t p = 0;
  glm::vec2 goal{0, 0};
  std::int64_t k0 = 0, k1 = 0;  // substeps: start and arrival
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Telekinesis& c, const Extent& e) { return check_deadline(c, e); }

template <class V>
void links(const Telekinesis& c, const Extent&, V&& v) {
  v.particle(c.p);
}

inline float smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return static_cast<float>(u * u * (3 - 2 * u));
}

inline void project(Telekinesis& c, const Solve& s) {
  double u0 = 0, u1 = 0;
  if (!deadline_leg(c, s, u0, u1)) return;
  const glm::vec2 start = s.xp[c.p];
  const float s0 = smoothstep(u0), s1 = smoothstep(u1);
  const float f = 1 - s0 > 1e-6f ? (s1 - s0) / (1 - s0) : 1.0f;
  s.x[c.p] = start + f * (c.goal - start);
}

}  // namespace fandeck
