// World: which records a substep solves, and in what order.
//
// Gauss-Seidel is sequential only where records share a node: two records
// that touch disjoint particles give the same bits in either order. The
// reference order of a sweep is creation order, run by run (a run is a
// stretch of records of one kind), with runs longer than one record swept
// backward on odd iterations when symmetric. Each direction's schedule lists
// the records by *level* in that order: a record's level is one more than
// that of any earlier record it conflicts with (it reads what the other
// writes, or writes what the other reads). Within a level records are
// independent, so they are grouped by kind into batches, solved back to back
// by one loop. Every node then sees the same operations in the same order as
// in the reference order, so the result is bit-identical, while consecutive
// records are independent and the CPU overlaps them instead of waiting on one
// long chain (a fan's blades, each a chain of sub-blades whose hinges and
// ranges alternate in creation order: twelve chains solved side by side).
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
// are evaluated once per substep, so this holds through the sweeps), by level,
// for forward sweeps and (when symmetric) backward ones.
void World::build_listed() {
  const Extent e = extent();
  const std::size_t nodes = asleep_.size();
  lv_read_.resize(nodes), lv_write_.resize(nodes), lv_gen_.resize(nodes, 0);
  list_schedule(sched_[0], false, e);
  if (config_.symmetric) list_schedule(sched_[1], true, e);
  active_dirty_ = false;
  sleep_changed_ = true;
}

// One direction: each record's level in its reference order, then the records
// by level.
void World::list_schedule(Schedule& sc, bool backward, const Extent& e) {
  Leveller lv{this, 0, -1, ++lv_generation_};
  lv_items_.clear();
  for (const Run& r : runs_) {
    const bool back = backward && r.end - r.begin > 1;
    for_kind(r.kind, [&](auto& v) {
      for (std::int32_t k = 0; k < r.end - r.begin; ++k) {
        const std::int32_t i = back ? r.end - 1 - k : r.begin + k;
        const auto& c = v[static_cast<std::size_t>(i)];
        if (!c.head.enabled || (c.head.condition >= 0 && !cond_val_[c.head.condition])) continue;
        lv_items_.push_back({lv.place(c, e), r.kind, i});
      }
    });
  }
  emit_by_level(sc, lv.top + 1);
}

// Stable counting sort of lv_items_ by (level, kind) into the schedule's
// batches. A level starts with the kind the one before ended with, so one
// batch carries on across levels (a chain of alternating kinds gives a batch
// per kind and level pair, not per record).
void World::emit_by_level(Schedule& sc, std::int32_t levels) {
  constexpr std::size_t K = Kinds::size;
  const std::size_t n = lv_items_.size();
  auto key = [&](const Leveled& l) { return static_cast<std::size_t>(l.level) * K + l.kind; };
  lv_count_.assign(static_cast<std::size_t>(std::max(levels, 1)) * K + 1, 0);
  for (const Leveled& l : lv_items_) ++lv_count_[key(l) + 1];
  for (std::size_t b = 1; b < lv_count_.size(); ++b) lv_count_[b] += lv_count_[b - 1];
  lv_sorted_.resize(n);
  {
    std::vector<std::int32_t>& at = lv_count_;  // bucket starts, advanced while filling
    for (const Leveled& l : lv_items_) lv_sorted_[static_cast<std::size_t>(at[key(l)]++)] = l;
  }
  // lv_count_[b] is now the end of bucket b (and the start of bucket b + 1).
  sc.listed.clear();
  sc.listed_batches.clear();
  auto bucket = [&](std::size_t b) {
    const std::int32_t from = b == 0 ? 0 : lv_count_[b - 1], to = lv_count_[b];
    if (from == to) return;
    const auto kind = lv_sorted_[static_cast<std::size_t>(from)].kind;
    const auto begin = static_cast<std::int32_t>(sc.listed.size());
    for (std::int32_t k = from; k < to; ++k) sc.listed.push_back(lv_sorted_[static_cast<std::size_t>(k)].index);
    if (!sc.listed_batches.empty() && sc.listed_batches.back().kind == kind)
      sc.listed_batches.back().end = static_cast<std::int32_t>(sc.listed.size());
    else
      sc.listed_batches.push_back({kind, begin, static_cast<std::int32_t>(sc.listed.size())});
  };
  std::size_t last = K;  // the kind the previous level ended with (none yet)
  for (std::size_t l = 0; l < static_cast<std::size_t>(std::max(levels, 0)); ++l) {
    if (last < K) bucket(l * K + last);
    std::size_t end_kind = last;
    for (std::size_t k = 0; k < K; ++k) {
      if (k == last) continue;
      const std::size_t b = l * K + k;
      if ((b == 0 ? 0 : lv_count_[b - 1]) == lv_count_[b]) continue;
      bucket(b);
      end_kind = k;
    }
    last = end_kind;
  }
}

// What the sweeps solve: the listed records less the dormant ones (no free
// node awake, at least one asleep). Nodes sleep and wake only between
// substeps, so this too holds through the sweeps; a subset of a levelled list
// keeps its order's meaning.
void World::build_active() {
  if (active_dirty_) build_listed();
  light_on_ = std::any_of(light_conds_.begin(), light_conds_.end(), [&](std::int16_t c) { return cond_val_[c] != 0; });
  for (int d = 0; d < (config_.symmetric ? 2 : 1); ++d) {
    filter_dormant(sched_[static_cast<std::size_t>(d)]);
    if (light_on_) filter_light(sched_[static_cast<std::size_t>(d)]);
  }
  sleep_changed_ = false;
}

// The early sweeps' list: the active one less the lightened records whose
// condition holds (conditions, like sleep, change only between substeps).
void World::filter_light(Schedule& sc) {
  sc.light.clear();
  sc.light_batches.clear();
  for (const Batch& b : sc.active_batches) {
    const auto begin = static_cast<std::int32_t>(sc.light.size());
    for_kind(b.kind, [&](auto& v) {
      for (std::int32_t k = b.begin; k < b.end; ++k) {
        const std::int32_t i = sc.active[static_cast<std::size_t>(k)];
        const std::int16_t l = v[static_cast<std::size_t>(i)].head.light;
        if (l < 0 || !cond_val_[static_cast<std::size_t>(l)]) sc.light.push_back(i);
      }
    });
    const auto end = static_cast<std::int32_t>(sc.light.size());
    if (end == begin) continue;
    if (!sc.light_batches.empty() && sc.light_batches.back().kind == b.kind) sc.light_batches.back().end = end;
    else sc.light_batches.push_back({b.kind, begin, end});
  }
}

void World::filter_dormant(Schedule& sc) {
  sc.active.resize(sc.listed.size());
  sc.active_batches.clear();
  const std::uint8_t* const dormant = rec_dormant_.data();
  const std::int32_t* const in = sc.listed.data();
  std::int32_t* const out = sc.active.data();
  std::int32_t end = 0;
  for (const Batch& b : sc.listed_batches) {
    const std::int32_t base = kind_base_[b.kind], begin = end;
    if (sleepers_ == 0) {
      for (std::int32_t k = b.begin; k < b.end; ++k) out[end++] = in[k];
    } else {
      for (std::int32_t k = b.begin; k < b.end; ++k) {  // branch-free compaction
        const std::int32_t i = in[k];
        out[end] = i;
        end += dormant[base + i] == 0;
      }
    }
    if (end == begin) continue;
    if (!sc.active_batches.empty() && sc.active_batches.back().kind == b.kind)
      sc.active_batches.back().end = end;  // a batch left out between two of one kind
    else
      sc.active_batches.push_back({b.kind, begin, end});
  }
  sc.active.resize(static_cast<std::size_t>(end));
}

// A node changed between awake and asleep: its records' counts follow. The
// active lists are filtered again only if a record's dormancy changed (at
// 10 000 blades a refilter costs more than the awake ones' solve).
void World::count_sleep(std::size_t node, int d_awake, int d_asleep) {
  if (adj_dirty_) {  // recounted with the adjacency
    sleep_changed_ = true;
    return;
  }
  const float w = node < x_.size() ? w_[node] : sw_[node - x_.size()];
  if (!(w > 0)) return;  // pinned nodes count for no record's dormancy
  for (std::uint32_t k = adj_start_[node]; k < adj_start_[node + 1]; ++k) {
    const std::size_t rec = static_cast<std::size_t>(kind_base_[adj_[k] >> 24]) + (adj_[k] & 0xffffffu);
    rec_awake_[rec] += d_awake;
    rec_asleep_[rec] += d_asleep;
    const std::uint8_t dormant = rec_awake_[rec] == 0 && rec_asleep_[rec] > 0;
    if (dormant != rec_dormant_[rec]) rec_dormant_[rec] = dormant, sleep_changed_ = true;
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
  rec_dormant_.assign(static_cast<std::size_t>(n), 0);
  const Extent e = extent();
  for_each_kind([&](auto& v) {
    using C = typename std::decay_t<decltype(v)>::value_type;
    const std::size_t base = static_cast<std::size_t>(kind_base_[kind_of<C>()]);
    for (std::size_t i = 0; i < v.size(); ++i) {
      Dormancy d{this};
      links(v[i], e, d);
      rec_awake_[base + i] = d.awake;
      rec_asleep_[base + i] = d.sleeping;
      rec_dormant_[base + i] = d.dormant();
    }
  });
  sleep_changed_ = true;
}

}  // namespace fandeck
