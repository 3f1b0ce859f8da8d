// World: which records a substep solves, and in what order.
//
// Gauss-Seidel is sequential only where records share a node: two records
// that touch disjoint particles give the same bits in either order. So each
// run is listed by *level* (a record's level is one more than that of any
// earlier record of the run it conflicts with: it reads what the other
// writes, or writes what the other reads), in creation order within a level.
// Every node then sees the same operations in the same order as in creation
// order, forward and backward, so the result is bit-identical, while
// consecutive records are independent and the CPU overlaps them instead of
// waiting on one long chain (a fan's blades, each a chain of sub-blades).
// This is graph colouring that keeps the solve order's meaning.
#include <algorithm>

#include "physics/world.h"

namespace fandeck {

// Dormant: no free node of the record is awake, and at least one sleeps.
struct World::Dormancy {
  const World* w;
  int awake = 0, sleeping = 0;
  void node(std::size_t n, float inverse_mass) {
    if (!(inverse_mass > 0)) return;
    (w->asleep_[n] ? sleeping : awake) += 1;
  }
  void particle(int i) { node(static_cast<std::size_t>(i), w->w_[static_cast<std::size_t>(i)]); }
  void scalar(int s) { node(static_cast<std::size_t>(w->particle_count() + s), w->sw_[static_cast<std::size_t>(s)]); }
  void everything() { awake = 1; }
  bool dormant() const { return awake == 0 && sleeping > 0; }
};

// The level of one record from the levels of the nodes it reads and writes.
struct World::Leveller {
  World* w;
  std::int32_t floor = 0, top = -1;  // no level below floor; the highest given
  std::uint32_t gen = 0;
  void node_fresh(std::size_t n) {
    if (w->lv_gen_[n] != gen) w->lv_gen_[n] = gen, w->lv_read_[n] = w->lv_write_[n] = -1;
  }
  template <class C>
  std::int32_t place(const C& c, const Extent& e) {
    struct Visit {
      Leveller* l;
      bool write;
      std::int32_t level = 0;
      bool all = false;
      std::size_t at(int i) const { return static_cast<std::size_t>(i); }
      void node(std::size_t n) {
        l->node_fresh(n);
        level = std::max(level, 1 + (write ? l->w->lv_read_[n] : l->w->lv_write_[n]));
      }
      void particle(int i) { node(at(i)); }
      void scalar(int s) { node(at(l->w->particle_count() + s)); }
      void everything() { all = true; }
    };
    Visit r{this, false, floor}, wr{this, true, floor};
    links(c, e, r);
    writes_of(c, e, wr);
    std::int32_t level = std::max(r.level, wr.level);
    if (r.all || wr.all) level = top + 1, floor = level + 1;  // touches anything: a barrier
    struct Mark {
      Leveller* l;
      bool write;
      std::int32_t level;
      void node(std::size_t n) {
        std::int32_t& v = write ? l->w->lv_write_[n] : l->w->lv_read_[n];
        v = std::max(v, level);
      }
      void particle(int i) { node(static_cast<std::size_t>(i)); }
      void scalar(int s) { node(static_cast<std::size_t>(l->w->particle_count() + s)); }
      void everything() {}
    };
    links(c, e, Mark{this, false, level});
    writes_of(c, e, Mark{this, true, level});
    top = std::max(top, level);
    return level;
  }
};

// Every record a substep may solve: enabled, its condition true (conditions
// are evaluated once per substep, so this holds through the sweeps), by level.
void World::build_listed() {
  listed_.clear();
  const Extent e = extent();
  const std::size_t nodes = asleep_.size();
  lv_read_.resize(nodes), lv_write_.resize(nodes), lv_gen_.resize(nodes, 0);
  for (Run& r : runs_) {
    r.listed = static_cast<std::int32_t>(listed_.size());
    Leveller lv{this, 0, -1, ++lv_generation_};
    lv_level_.clear();
    for_kind(r.kind, [&](auto& v) {
      for (std::int32_t i = r.begin; i < r.end; ++i) {
        const auto& c = v[static_cast<std::size_t>(i)];
        if (!c.head.enabled || (c.head.condition >= 0 && !cond_val_[c.head.condition])) continue;
        listed_.push_back(i);
        lv_level_.push_back(lv.place(c, e));
      }
    });
    r.listed_end = static_cast<std::int32_t>(listed_.size());
    sort_by_level(r.listed, lv.top + 1);
  }
  active_dirty_ = false;
  sleep_changed_ = true;
}

// What the sweeps solve: the listed records less the dormant ones (no free
// node awake, at least one asleep). Nodes sleep and wake only between
// substeps, so this too holds through the sweeps; a subset of a levelled list
// keeps its order's meaning.
void World::build_active() {
  if (active_dirty_) build_listed();
  active_.clear();
  const std::int32_t* const awake = rec_awake_.data();
  const std::int32_t* const asleep = rec_asleep_.data();
  for (Run& r : runs_) {
    r.act = static_cast<std::int32_t>(active_.size());
    const std::int32_t base = kind_base_[r.kind];
    for (std::int32_t k = r.listed; k < r.listed_end; ++k) {
      const std::int32_t i = listed_[static_cast<std::size_t>(k)];
      if (sleepers_ > 0 && awake[base + i] == 0 && asleep[base + i] > 0) continue;
      active_.push_back(i);
    }
    r.act_end = static_cast<std::int32_t>(active_.size());
  }
  sleep_changed_ = false;
}

// A node changed between awake and asleep: its records' counts follow.
void World::count_sleep(std::size_t node, int d_awake, int d_asleep) {
  sleep_changed_ = true;
  if (adj_dirty_) return;  // recounted with the adjacency
  const float w = node < x_.size() ? w_[node] : sw_[node - x_.size()];
  if (!(w > 0)) return;  // pinned nodes count for no record's dormancy
  for (std::uint32_t k = adj_start_[node]; k < adj_start_[node + 1]; ++k) {
    const std::size_t rec = static_cast<std::size_t>(kind_base_[adj_[k] >> 24]) + (adj_[k] & 0xffffffu);
    rec_awake_[rec] += d_awake;
    rec_asleep_[rec] += d_asleep;
  }
}

// Each record's free nodes awake and asleep, from scratch.
void World::count_all_sleep() {
  std::int32_t n = 0;
  std::size_t kind = 0;
  for_each_kind([&](auto& v) {
    kind_base_[kind++] = n;
    n += static_cast<std::int32_t>(v.size());
  });
  kind_base_[kind] = n;
  rec_awake_.assign(static_cast<std::size_t>(n), 0);
  rec_asleep_.assign(static_cast<std::size_t>(n), 0);
  const Extent e = extent();
  for_each_kind([&](auto& v) {
    using C = typename std::decay_t<decltype(v)>::value_type;
    const std::size_t base = static_cast<std::size_t>(kind_base_[kind_of<C>()]);
    for (std::size_t i = 0; i < v.size(); ++i) {
      Dormancy d{this};
      links(v[i], e, d);
      rec_awake_[base + i] = d.awake;
      rec_asleep_[base + i] = d.sleeping;
    }
  });
  sleep_changed_ = true;
}

// Stable counting sort of listed_[from, end) by lv_level_.
void World::sort_by_level(std::int32_t from, std::int32_t levels) {
  const std::size_t n = lv_level_.size();
  if (levels <= 1 || n <= 1) return;
  lv_count_.assign(static_cast<std::size_t>(levels) + 1, 0);
  for (std::int32_t l : lv_level_) ++lv_count_[static_cast<std::size_t>(l) + 1];
  for (std::size_t l = 1; l < lv_count_.size(); ++l) lv_count_[l] += lv_count_[l - 1];
  lv_sorted_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    lv_sorted_[lv_count_[static_cast<std::size_t>(lv_level_[k])]++] = listed_[from + k];
  std::copy(lv_sorted_.begin(), lv_sorted_.end(), listed_.begin() + from);
}

}  // namespace fandeck
