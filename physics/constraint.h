// Constraint records. Each kind is a plain struct kept in its own contiguous
// array inside the World; the solve order is the creation order (runs of one
// kind are solved by one tight loop). No heap object, no virtual call per
// constraint or particle. Tweak a record through World::get<Kind>(id).
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace fandeck {

class World;

enum class ConstraintKind : std::uint8_t {
  distance, pivot, angle_range, bounds, point_goal, centre_goal, shape_match,
  scalar_goal, scalar_range, grab, telekinesis, custom,
};
inline constexpr int kConstraintKinds = 12;

struct ConstraintId {
  ConstraintKind kind = ConstraintKind::distance;
  std::int32_t index = -1;
  bool valid() const { return index >= 0; }
  friend bool operator==(const ConstraintId&, const ConstraintId&) = default;
};

// Shared by every record: the paper's Relax[strength, condition].
struct ConstraintHead {
  std::uint16_t stiffness = 0;   // index into World's stiffness table
  std::int16_t condition = -1;   // World condition index; -1 = always
  bool enabled = true;
  float lambda = 0;              // XPBD multiplier (x row), reset each substep
  float lambda_y = 0;            // second row for 2-D goals
};

enum class DistanceMode : std::uint8_t { equal, at_least, at_most };

// |x_b - x_a| = rest (a rod or spring), >= rest (collision of two discs, a
// strut) or <= rest (a rope; the paper's detach-by-distance test).
struct Distance {
  std::int32_t a = 0, b = 0;
  float rest = 0;
  DistanceMode mode = DistanceMode::equal;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Particle p sits on the point a + t (b - a) of another body (t = 0 with
// a == b: on particle a). A blade's hinge on its ring.
struct Pivot {
  std::int32_t p = 0, a = 0, b = 0;
  float t = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// The angle of segment p->q, measured from segment r0->r1 (or from the +x axis
// when r0 < 0), stays within [lo, hi] (wrapped, radians, clockwise on screen
// positive). lo == hi is an angle spring: a rotation goal about the pivot p.
// With scalar >= 0 the range is [lo + lo_per_scalar s, hi + hi_per_scalar s]
// (e.g. the fan's open state): read only, or, with push_scalar, coupled both
// ways (moving the angle moves the scalar, by its inverse mass).
struct AngleRange {
  std::int32_t p = 0, q = 0, r0 = -1, r1 = -1;
  float lo = 0, hi = 0;
  std::int32_t scalar = -1;
  float lo_per_scalar = 0, hi_per_scalar = 0;
  bool push_scalar = false;
  // Shock propagation (Guendelman et al. 2003): the segment met first in the
  // current sweep direction is treated as immovable, so a push travels down a
  // whole chain of ordered blades in one sweep instead of fading by half per
  // link; alternate sweeps (odd iterations) carry pushes the other way.
  // Sides of very different mass (over 4x) are weighted by mass as usual.
  bool shock = false;
  // p and r0 sit on hinges: turn the segments about them (move q and r1 only),
  // rather than waste half of each correction on a pivot the hinge pulls back.
  bool hinged = false;
  // Derived by World::refresh(): mid-range direction and half-width, so the
  // solver tests containment with products only, and the bounds' directions
  // to measure a violation from the nearer bound.
  float cos_mid = 1, sin_mid = 0, sin2_half = 0;
  float cos_lo = 1, sin_lo = 0, cos_hi = 1, sin_hi = 0;
  bool wide = false;  // half-width > 90 degrees (test the complement cone)
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Particle p stays inside the box [lo, hi] (Jakobsen's world box).
struct Bounds {
  std::int32_t p = 0;
  glm::vec2 lo{0, 0}, hi{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Lerp particle p toward a goal point.
struct PointGoal {
  std::int32_t p = 0;
  glm::vec2 goal{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Move a body's centre (mass-weighted, free particles) toward a goal.
struct CentreGoal {
  std::int32_t body = 0;
  glm::vec2 goal{0, 0};
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Pull a body toward its rest shape (scaled), best-fit rotated and centred:
// rigid-ish bodies and morphing without per-pair rods.
struct ShapeMatch {
  std::int32_t body = 0;
  float scale = 1;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

struct ScalarGoal {
  std::int32_t s = 0;
  float goal = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

struct ScalarRange {
  std::int32_t s = 0;
  float lo = 0, hi = 1;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// A finger's grip: the point a + t (b - a) + offset * unit normal of a->b
// follows target. Solved where it sits in the list, usually last, so its
// super strength has the final word while everything else still acts.
struct Grab {
  std::int32_t a = 0, b = 0;
  float t = 0, offset = 0;
  glm::vec2 target{0, 0};
  bool hinged = false;  // a sits on a hinge: swing the segment about it, move only b
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Telekinesis: particle p arrives at goal exactly at time t1 (s), on an
// ease-in-out path replanned every substep from where it actually is, so
// constraints solved after it (collisions) still push it around. After t1 it
// holds the goal until disabled. Applied once per substep.
struct Telekinesis {
  std::int32_t p = 0;
  glm::vec2 goal{0, 0};
  double t0 = 0, t1 = 0;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

// Your own constraint: a function called in order, each iteration, with the
// per-iteration share k of its stiffness. See world.h for an example.
using CustomFn = void (*)(World& world, void* user, float k);
struct Custom {
  CustomFn fn = nullptr;
  void* user = nullptr;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

}  // namespace fandeck
