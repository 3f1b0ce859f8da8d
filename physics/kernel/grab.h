// Grab: a finger's grip. The point a + t (b - a) + offset * unit normal of
// a->b follows target. Solved where it sits in the list, usually last, so its
// super strength has the final word while everything else still acts.
#pragma once

#include <cmath>

#include "physics/angle.h"
#include "physics/constraint.h"

namespace fandeck {

// How a grip moves its segment. On a hinge (a sits on it) only b moves:
// `swing` turns the segment about a until the gripped point lies on the line
// from a to the finger (the finger slides along the blade, as on a real fan
// deck); `tug` pulls the gripped point onto the finger outright, so a pull
// away from the hinge strains it (through the segment's own rod) until it
// tears. A tug's reach is 1/t of the pull: near the hinge, with nothing to
// tear, its fight with the rod and the hinge grows each sweep.
enum class GrabHold : std::uint8_t { free, swing, tug };

struct Grab {
  static constexpr const char* kName = "Grab";
  std::int32_t a = 0, b = 0;
  float t = 0, offset = 0;
  glm::vec2 target{0, 0};
  GrabHold hold = GrabHold::free;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Grab& c, const Extent& e) {
  if (!e.particle(c.a) || !e.particle(c.b)) return "particle out of range";
  if (!finite(c.t) || !finite(c.offset) || !finite(c.target)) return "grip point not finite";
  return nullptr;
}

inline void prepare(Grab& c) {
  if (c.a == c.b) c.t = 0;
}

template <class V>
void links(const Grab& c, const Extent&, V&& v) {
  v.particle(c.a), v.particle(c.b);
}

// The grip point now: a + t (b - a) + offset * unit normal; x(i) is
// particle i's position (the solver's array or the World's accessor).
template <class Position>
glm::vec2 grab_point(const Grab& c, Position&& x) {
  const float t = c.t, u = 1 - t;
  glm::vec2 m = u * x(c.a) + t * x(c.b);
  if (c.offset != 0) {
    const glm::vec2 d = x(c.b) - x(c.a);
    const float l2 = d.x * d.x + d.y * d.y;
    if (l2 > 1e-12f) m += (c.offset / std::sqrt(l2)) * glm::vec2{-d.y, d.x};
  }
  return m;
}

// A swing: one row, the arc at the grip's radius r still to turn, moved
// through b (reach r / |b - a|), so the correction is bounded by the angle
// whatever the radius.
inline void project_swing(Grab& c, const Solve& s, glm::vec2 m) {
  glm::vec2* x = s.x;
  const glm::vec2 d = x[c.b] - x[c.a], r = m - x[c.a], g = c.target - x[c.a];
  const float L = std::sqrt(d.x * d.x + d.y * d.y), rm = std::sqrt(r.x * r.x + r.y * r.y);
  const float wb = s.w[c.b];
  if (!(L > 1e-6f) || !(rm > 1e-6f) || !(wb > 0) || !(g.x * g.x + g.y * g.y > 1e-12f)) return;
  const float reach = rm / L, W = wb * reach * reach;
  const glm::vec2 side = perp(d) / L;  // where b goes as the segment turns
  const float C = -rm * std::atan2(cross(r, g), r.x * g.x + r.y * g.y);
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  float dC = 0;
  if (k.gamma != 0) {
    const glm::vec2 v = x[c.b] - s.xp[c.b];
    dC = reach * (v.x * side.x + v.y * side.y);
  }
  const float dl = row(k, C, W, c.head.lambda, dC);
  x[c.b] += (wb * reach * dl) * side;
}

inline void project(Grab& c, const Solve& s) {
  glm::vec2* x = s.x;
  const glm::vec2 m = grab_point(c, [x](std::int32_t i) { return x[i]; });
  if (c.hold == GrabHold::swing && c.b != c.a) return project_swing(c, s, m);
  const float t = c.t, u = 1 - t;
  const float wa = c.hold != GrabHold::free ? 0 : s.w[c.a], wb = c.b != c.a ? s.w[c.b] : 0;
  const float W = wa * u * u + wb * t * t;
  if (!(W > 1e-12f)) return;
  const glm::vec2 C = m - c.target;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  glm::vec2 v{0, 0};
  if (k.gamma != 0) v = u * (x[c.a] - s.xp[c.a]) + t * (x[c.b] - s.xp[c.b]);
  const glm::vec2 dl{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
  x[c.a] += (wa * u) * dl;
  if (c.b != c.a) x[c.b] += (wb * t) * dl;
}

}  // namespace fandeck
