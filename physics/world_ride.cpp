// World: riders. A rider is a particle carried rigidly by two others instead
// of simulated: the fan's folded sub-blades lie on their blade, and solving
// eight rods per blade to the 8 sweeps such chains need cost three quarters
// of every moving step while nothing in them moved relative to the blade.
// To the rest of the world a rider is a sleeper (immovable, its records
// dormant) that the step moves with its frame. It does not weigh on the
// frame: lumping a folded family's mass on its blade made the blade five
// times as heavy to every spring that moves it (they are as fast whatever
// the mass, so they pulled five times as hard): a torn blade jerked the fan
// 15 px instead of 4, a turned cover ran 12 degrees ahead of the finger.
// Solved, a family hung on its blade through soft springs and a one-sided
// order, and loaded it far less than rigidly.

#include <algorithm>

#include "physics/world.h"

namespace fandeck {

int World::add_rider(int p, int a, int b, glm::vec2 local, int condition) {
  if (!valid_particle(p) || !valid_particle(a) || !valid_particle(b)) misuse("World::add_rider: particle out of range");
  if (p == a || p == b || a == b) misuse("World::add_rider: the rider and its frame's two particles must differ");
  if (!(w_[static_cast<std::size_t>(p)] > 0)) misuse("World::add_rider: a pinned particle does not ride");
  if (!finite(local)) misuse("World::add_rider: local position not finite");
  if (condition < 0 || condition >= static_cast<int>(conds_.size())) misuse("World::add_rider: no such condition");
  for (const Rider& r : riders_)
    if (r.p == p) misuse("World::add_rider: the particle rides already");
  riders_.push_back({p, a, b, local, static_cast<std::int16_t>(condition), false});
  if (std::find(ride_conds_.begin(), ride_conds_.end(), condition) == ride_conds_.end())
    ride_conds_.push_back(static_cast<std::int16_t>(condition));
  conds_stale_ = true;
  return static_cast<int>(riders_.size() - 1);
}

bool World::riding(int rider) const {
  if (rider < 0 || rider >= static_cast<int>(riders_.size())) misuse("World::riding: no such rider");
  return riders_[static_cast<std::size_t>(rider)].on;
}

// Getting off, as the conditions are read (before the solve): placed where
// the frame has just taken it, then woken, it is solved from this substep.
void World::rides_off() {
  for (Rider& r : riders_) {
    if (!r.on || cond_val_[static_cast<std::size_t>(r.condition)]) continue;
    r.on = false;
    if (!asleep_[r.a] || !asleep_[r.b]) place(r);
    riding_[static_cast<std::size_t>(r.p)] = 0;
    rouse(r.p);
  }
}

// Getting on, at the end of a substep: its conditions read again then, so
// that a ride that begins as things fall asleep begins in that substep, not
// whenever the conditions are next read (a sleeping world stepped and one
// whose idle steps were skipped would part). Put to sleep; placed once the
// frame moves.
void World::rides_on() {
  ++readings_;
  for (const std::int16_t c : ride_conds_) cond_val_[static_cast<std::size_t>(c)] = conds_[static_cast<std::size_t>(c)](*this) ? 1 : 0;
  for (Rider& r : riders_) {
    if (r.on || !cond_val_[static_cast<std::size_t>(r.condition)]) continue;
    r.on = true;
    const auto p = static_cast<std::size_t>(r.p);
    if (!asleep_[p]) fall_asleep(r.p);
    riding_[p] = 1;
  }
}

void World::place(const Rider& r) {
  const glm::vec2 e = x_[r.b] - x_[r.a], ep = xp_[r.b] - xp_[r.a];
  x_[r.p] = x_[r.a] + r.local.x * e + r.local.y * glm::vec2{-e.y, e.x};
  xp_[r.p] = xp_[r.a] + r.local.x * ep + r.local.y * glm::vec2{-ep.y, ep.x};
}

// A rider of a sleeping frame is left as it is (bit for bit: a sleeping
// world stepped is one not stepped); it is placed once its frame moves.
void World::place_riders() {
  for (const Rider& r : riders_)
    if (r.on && (!asleep_[r.a] || !asleep_[r.b])) place(r);
}

}  // namespace fandeck
