// What Telekinesis and Homing share: particle p must be on its goal, at
// rest, at substep k1, and holds it after that until disabled. They differ
// only in the path: telekinesis plans from where the particle is (momentum
// dropped), homing lets a thrown particle keep flying and bends it in.
#pragma once

#include <cstdint>

#include "physics/constraint.h"

namespace fandeck {

template <class C>
const char* check_deadline(const C& c, const Extent& e) {
  if (!e.particle(c.p)) return "particle out of range";
  if (!finite(c.goal)) return "goal not finite";
  if (c.k1 < c.k0) return "arrives before it starts";
  return nullptr;
}

// The flight's progress over this substep, from u0 to u1 (0 at k0, 1 at
// k1). False where the path has nothing to do: a pinned particle, or one
// that has arrived, which is then put on the goal at rest.
template <class C>
bool deadline_leg(const C& c, const Solve& s, double& u0, double& u1) {
  if (!(s.w[c.p] > 0)) return false;
  const double span = static_cast<double>(c.k1 - c.k0);
  u0 = span > 0 ? static_cast<double>(s.substep - c.k0) / span : 1.0;
  u1 = span > 0 ? static_cast<double>(s.substep + 1 - c.k0) / span : 1.0;
  if (u1 >= 1) {
    s.x[c.p] = c.goal;
    s.xp[c.p] = c.goal;
    return false;
  }
  s.keep_awake(c.p);
  return true;
}

}  // namespace fandeck
