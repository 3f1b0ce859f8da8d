// Distance: |x_b - x_a| = rest (a rod or spring), >= rest (two discs that
// collide) or <= rest (a rope; the paper's detach-by-distance test).
#pragma once

#include <cmath>

#include "physics/constraint.h"

namespace fandeck {

enum class DistanceMode : std::uint8_t { equal, at_least, at_most };

struct Distance {
  static constexpr const char* kName = "Distance";
  std::int32_t a = 0, b = 0;
  float rest = 0;
  DistanceMode mode = DistanceMode::equal;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Distance& c, const Extent& e) {
  if (!e.particle(c.a) || !e.particle(c.b)) return "particle out of range";
  if (!finite(c.rest) || c.rest < 0) return "rest length not a finite length";
  return nullptr;
}

template <class V>
void links(const Distance& c, const Extent&, V&& v) {
  v.particle(c.a), v.particle(c.b);
}

inline void project(Distance& c, const Solve& s) {
  glm::vec2* x = s.x;
  const glm::vec2 d = x[c.b] - x[c.a];
  const float l2 = d.x * d.x + d.y * d.y, rr = c.rest * c.rest;
  switch (c.mode) {
    case DistanceMode::equal:
      if (std::fabs(l2 - rr) <= 2 * c.rest * s.slop + s.slop * s.slop) return;
      break;
    case DistanceMode::at_least: if (l2 >= rr) return; break;
    case DistanceMode::at_most: if (l2 <= rr) return; break;
  }
  const float wa = s.w[c.a], wb = s.w[c.b], W = wa + wb;
  if (!(W > 0)) return;
  const float l = std::sqrt(l2);
  const glm::vec2 n = l > 1e-12f ? d / l : glm::vec2{1, 0};
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  float dC = 0;
  if (k.gamma != 0) {
    const glm::vec2 v = (x[c.b] - s.xp[c.b]) - (x[c.a] - s.xp[c.a]);
    dC = n.x * v.x + n.y * v.y;
  }
  const float dl = row(k, l - c.rest, W, c.head.lambda, dC);
  x[c.a] -= (wa * dl) * n;
  x[c.b] += (wb * dl) * n;
}

}  // namespace fandeck
