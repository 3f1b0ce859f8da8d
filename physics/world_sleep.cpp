// World: sleeping. Why per particle, with sleepers immovable: a fan is one
// connected web (every blade hinges on the ring), so Box2D-style islands
// would keep it all awake while one blade moves; and letting constraints
// nudge a sleeper (as they did when it merely stopped integrating) meant the
// slop dead-bands and the residual of a few Gauss-Seidel sweeps pushed it a
// hair every step, so it never stayed asleep (the 0.1 px/s creep). A sleeper
// is frozen exactly and holds still like a pinned particle until something
// that really moves reaches it through a constraint.
#include <algorithm>

#include "physics/world.h"

namespace fandeck {

// Every write wakes what it writes, so waking is also where the conditions
// learn that their inputs may have changed.
void World::wake_particle(int i) {
  conds_stale_ = true;
  rouse(i);
}

void World::wake_scalar(int s) {
  conds_stale_ = true;
  rouse(particle_count() + s);
}

void World::rouse(int node) {
  const auto n = static_cast<std::size_t>(node);
  calm_[n] = 0;
  if (!asleep_[n] || (n < riding_.size() && riding_[n])) return;  // a rider wakes only by getting off
  asleep_[n] = 0;
  --sleepers_;
  ++awake_free_;
  const int P = particle_count();
  if (node < P) wk_[n] = w_[n];
  else swk_[n - P] = sw_[n - P];
  count_sleep(n, +1, -1);  // its dormant records are solved again (multipliers from 0)
}

void World::wake_all() {
  conds_stale_ = true;
  for (std::size_t n = 0; n < asleep_.size(); ++n) {
    calm_[n] = 0;
    if (asleep_[n]) rouse(static_cast<int>(n));
  }
  active_dirty_ = true;
}

// A pinned particle does not sleep, so moving one by hand must wake whatever
// it holds.
void World::moved_pinned(int i) {
  if (w_[static_cast<std::size_t>(i)] == 0 && sleepers_ > 0) wake_all();
}

void World::fall_asleep(int node) {
  const auto n = static_cast<std::size_t>(node);
  asleep_[n] = 1;
  moving_[n] = 0;
  ++sleepers_;
  --awake_free_;
  count_sleep(n, -1, +1);
  const int P = particle_count();
  if (node < P) {
    wk_[n] = 0;
    xp_[n] = x_[n];  // frozen exactly: no creeping drift
  } else {
    swk_[n - P] = 0;
    sp_[n - P] = s_[n - P];
  }
}

void World::rebuild_adjacency() {
  const int P = particle_count();
  const std::size_t nodes = asleep_.size();
  adj_start_.assign(nodes + 1, 0);
  struct Visit {
    int P;
    std::uint32_t tag;
    std::vector<std::uint32_t>* start;
    std::vector<std::uint32_t>* fill;
    std::vector<std::uint32_t>* adj;
    void node(int n) {
      if (fill) (*adj)[(*fill)[n]++] = tag;
      else ++(*start)[n + 1];
    }
    void particle(int i) { node(i); }
    void scalar(int s) { node(P + s); }
    void everything() {}
  };
  std::vector<std::uint32_t> fill;
  auto each = [&](Visit vis) {
    for_each_kind([&](auto& v) {
      using C = typename std::decay_t<decltype(v)>::value_type;
      for (std::size_t i = 0; i < v.size(); ++i) {
        vis.tag = std::uint32_t(kind_of<C>()) << 24 | static_cast<std::uint32_t>(i);
        links(v[i], extent(), vis);
      }
    });
  };
  each({P, 0, &adj_start_, nullptr, nullptr});
  for (std::size_t n = 0; n < nodes; ++n) adj_start_[n + 1] += adj_start_[n];
  adj_.assign(adj_start_[nodes], 0);
  fill.assign(adj_start_.begin(), adj_start_.end() - 1);
  each({P, 0, &adj_start_, &fill, &adj_});
  adj_dirty_ = false;
  count_all_sleep();
}

// Before the solve: a node that moves wakes every sleeper it shares an active
// constraint with (the woken do not move yet, so this does not cascade).
void World::propagate_wake() {
  struct Rouse {
    World* w;
    void particle(int i) const { if (w->asleep_[static_cast<std::size_t>(i)]) w->rouse(i); }
    void scalar(int s) const { particle(w->particle_count() + s); }
    void everything() const {}
  };
  const std::size_t nodes = asleep_.size();
  for (std::size_t n = 0; n < nodes && sleepers_ > 0; ++n) {
    if (!moving_[n]) continue;
    for (std::uint32_t k = adj_start_[n]; k < adj_start_[n + 1]; ++k) {
      const std::uint32_t kind = adj_[k] >> 24, index = adj_[k] & 0xffffffu;
      if (rec_asleep_[static_cast<std::size_t>(kind_base_[kind]) + index] == 0) continue;  // no sleeper on it
      for_kind(static_cast<ConstraintKind>(kind), [&](auto& v) {
        const auto& c = v[index];
        if (!c.head.enabled || (c.head.condition >= 0 && !cond_val_[c.head.condition])) return;
        links(c, extent(), Rouse{this});
      });
    }
  }
}

}  // namespace fandeck
