// World: the step (integrate, conditions, relaxation sweeps, repair, sleep).
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "physics/world.h"

namespace fandeck {

// Flattened: each kind's projection inlined into its own loop (no call per record).
template <class C>
[[gnu::flatten]] void World::solve_batch(std::vector<C>& v, const std::int32_t* from, const std::int32_t* to,
                                         bool first, const Solve& s) {
  if constexpr (once_per_substep<C>()) {
    if (!first) return;
  }
  C* const rec = v.data();
  if (first)
    for (const std::int32_t* k = from; k < to; ++k) rec[*k].head.lambda = rec[*k].head.lambda_y = 0;
  for (const std::int32_t* k = from; k < to; ++k) {
    C& c = rec[*k];
    if (!c.head.enabled) continue;  // a kernel may break itself mid-substep
    project(c, s);
  }
}

void World::after_edits() {
  for (const Edit& e : edits_) {
    for_kind(e.id.kind, [&](auto& v) {
      auto& c = v[static_cast<std::size_t>(e.id.index)];
      prepare_record(c);
      wake_links(c);
      if (links_print(c) != e.links) adj_dirty_ = active_dirty_ = true;
    });
  }
  edits_.clear();
}

bool World::evaluate_conditions() {
  ++readings_;
  bool changed = false;
  for (std::size_t c = 0; c < conds_.size(); ++c) {
    const std::uint8_t v = conds_[c](*this) ? 1 : 0;
    cond_flip_[c] = v != cond_val_[c];
    changed |= cond_flip_[c] != 0;
    cond_val_[c] = v;
  }
  if (changed) wake_flipped();
  conds_stale_ = false;
  return changed;
}

// Constraints came: what they link wakes. The rest sleeps on, and so does
// what a constraint that went held: with no gravity, a sleeper it held has
// nothing else pulling it, and waking then depended on when the conditions
// were read, so a sleeping world stepped and one whose idle steps were
// skipped parted (a folded family gets on its blade once both sleep).
void World::wake_flipped() {
  for_each_kind([&](auto& v) {
    for (auto& c : v) {
      const auto k = static_cast<std::size_t>(c.head.condition);
      if (c.head.condition >= 0 && cond_flip_[k] && cond_val_[k]) wake_links(c);
    }
  });
  active_dirty_ = true;
}

void World::step() {
  after_edits();
  // Everything asleep: nothing would move, so nothing is computed; the
  // conditions are read again only if something they read has changed.
  const bool idle = awake_free_ == 0 && morphs_.empty() && !(conds_stale_ && evaluate_conditions());
  if (!idle) {
    const std::int64_t n0 = substeps_done();
    for (int k = 0; k < config_.substeps; ++k) substep_once(n0 + k);
  }
  ++steps_;
  const std::int64_t hz = config_.step_hz;
  clock_us_ = std::max(clock_us_, (steps_ / hz) * 1000000 + (steps_ % hz) * 1000000 / hz);
}

std::int64_t World::advance_to_us(std::int64_t t_us) {
  if (t_us <= clock_us_) return 0;
  clock_us_ = t_us;
  const std::int64_t hz = config_.step_hz;
  // floor(t_us * hz / 1e6) without overflow for any int64 time.
  const std::int64_t target = (t_us / 1000000) * hz + (t_us % 1000000) * hz / 1000000;
  std::int64_t n = 0;
  if (target - steps_ > config_.max_catch_up_steps) steps_ = target - config_.max_catch_up_steps;  // a stall: skip
  while (steps_ < target) {
    step();
    ++n;
  }
  clock_us_ = t_us;
  return n;
}

std::int64_t World::advance_to_us(std::int64_t t_us, const std::function<void()>& after_step) {
  const std::int64_t hz = config_.step_hz;
  const std::int64_t target = (t_us / 1000000) * hz + (t_us % 1000000) * hz / 1000000;
  if (target - steps_ > config_.max_catch_up_steps) {  // a stall: skip ahead, as above
    const std::int64_t n = advance_to_us(t_us);
    if (after_step) after_step();
    return n;
  }
  std::int64_t n = 0;
  while (steps_ < target) {  // one step at a time
    const std::int64_t k = steps_ + 1;  // the first microsecond at which step k is due
    n += advance_to_us((k / hz) * 1000000 + ((k % hz) * 1000000 + hz - 1) / hz);
    if (after_step) after_step();
  }
  advance_to_us(t_us);
  return n;
}

std::int64_t World::advance_us(std::int64_t dt_us) {
  if (dt_us <= 0) return 0;
  return advance_to_us(clock_us_ + dt_us);
}

void World::advance_morphs(std::int64_t n) {
  for (auto it = morphs_.begin(); it != morphs_.end();) {
    const double u = it->k1 > it->k0 ? static_cast<double>(n + 1 - it->k0) / static_cast<double>(it->k1 - it->k0) : 1.0;
    const float v = it->from + (it->to - it->from) * smoothstep(u);
    if (it->id.kind == kind_of<Distance>()) {
      Distance& d = store<Distance>()[static_cast<std::size_t>(it->id.index)];
      d.rest = v;
      wake_links(d);
    } else {
      ShapeMatch& m = store<ShapeMatch>()[static_cast<std::size_t>(it->id.index)];
      m.scale = v;
      wake_links(m);
    }
    it = u >= 1 ? morphs_.erase(it) : it + 1;
  }
}

void World::substep_once(std::int64_t n) {
  const double h = substep();
  advance_morphs(n);
  integrate(static_cast<float>(h));
  evaluate_conditions();
  if (!riders_.empty()) rides_off();
  if (adj_dirty_) rebuild_adjacency();
  if (sleepers_ > 0 && awake_free_ > 0) propagate_wake();
  // Sweep parity runs on across substeps, so one sweep per substep still
  // alternates direction.
  const std::int64_t sweeps = n * config_.iterations;
  for (int it = 0; it < config_.iterations; ++it) solve(n, it, ((sweeps + it) & 1) != 0);
  sanitize(static_cast<float>(h));
  if (!riders_.empty()) rides_on(), place_riders();  // after the frames' last move
  conds_stale_ = true;  // the sweeps moved what the conditions read (then it may all sleep)
}

void World::solve(std::int64_t n, int sweep, bool odd) {
  const bool first = sweep == 0;
  const Solve s{x_.data(),    xp_.data(),    wk_.data(),    s_.data(),      sp_.data(),
                swk_.data(),  s_lo_.data(),  s_hi_.data(),  bodies_.data(), rest_.data(),
                coeffs_.data(), calm_.data(), config_.slop, odd,           n,
                this,         sw_.data()};
  if (first && (active_dirty_ || sleep_changed_)) build_active();
  const Schedule& sc = sched_[config_.symmetric && odd ? 1 : 0];
  // Lightened records sit out the sweeps before the last light_iterations
  // (their multipliers are still reset on the first).
  const bool light = light_on_ && config_.iterations - sweep > config_.light_iterations;
  if (first && light)
    for (const Batch& b : sc.active_batches)
      for_kind(b.kind, [&](auto& v) {
        for (std::int32_t k = b.begin; k < b.end; ++k) {
          auto& h = v[static_cast<std::size_t>(sc.active[static_cast<std::size_t>(k)])].head;
          h.lambda = h.lambda_y = 0;
        }
      });
  const std::int32_t* const a = light ? sc.light.data() : sc.active.data();
  for (const Batch& b : light ? sc.light_batches : sc.active_batches)
    for_kind(b.kind, [&](auto& v) { solve_batch(v, a + b.begin, a + b.end, first, s); });
}

void World::integrate(float h) {
  const float decay = decay_;
  const glm::vec2 g = config_.gravity * (h * h);
  const float eps = config_.sleep_speed * h, eps2 = eps * eps;
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (asleep_[i]) continue;  // frozen until something wakes it
    const glm::vec2 x = x_[i];
    if (w_[i] == 0) {
      xp_[i] = x;
      continue;
    }
    const glm::vec2 d = (x - xp_[i]) * decay + g;
    x_[i] = x + d;
    xp_[i] = x;
    moving_[i] = d.x * d.x + d.y * d.y > eps2;
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (asleep_[n + i]) continue;
    const float s = s_[i];
    if (sw_[i] == 0) {
      sp_[i] = s;
      continue;
    }
    const float d = (s - sp_[i]) * decay;
    s_[i] = s + d;
    sp_[i] = s;
    moving_[n + i] = std::fabs(d) > config_.scalar_rest;
  }
}

void World::sanitize(float h) {
  const float vmax = config_.max_speed * h;
  const float lim = config_.limit;
  const float eps = config_.sleep_speed * h, eps2 = eps * eps;
  const bool can_sleep = config_.sleep && store<Custom>().empty();
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (asleep_[i]) continue;  // nothing moved it: constraints see it as pinned
    glm::vec2 x = x_[i], xp = xp_[i];
    if (!finite(xp) || !finite(x)) ++repairs_;
    if (!finite(xp)) xp = finite(x) ? x : glm::vec2{0, 0};
    if (!finite(x)) x = xp;
    x = glm::clamp(x, glm::vec2(-lim), glm::vec2(lim));
    const glm::vec2 d = x - xp;
    const float d2 = d.x * d.x + d.y * d.y;
    if (!(d2 <= vmax * vmax)) xp = x - d * (vmax / std::sqrt(d2));
    x_[i] = x;
    xp_[i] = xp;
    if (w_[i] == 0) continue;
    if (d2 > eps2) calm_[i] = 0;
    else if (calm_[i] < calm_needed_) ++calm_[i];
    if (calm_[i] == calm_needed_ && can_sleep) fall_asleep(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (asleep_[n + i]) continue;
    if (!finite(sp_[i]) || !finite(s_[i])) ++repairs_;
    if (!finite(sp_[i])) sp_[i] = finite(s_[i]) ? s_[i] : 0;
    if (!finite(s_[i])) s_[i] = sp_[i];
    s_[i] = std::clamp(s_[i], std::max(-lim, s_lo_[i]), std::min(lim, s_hi_[i]));
    const float d = s_[i] - sp_[i];
    if (std::fabs(d) > vmax) sp_[i] = s_[i] - (d > 0 ? vmax : -vmax);
    if (sw_[i] == 0) continue;
    std::uint16_t& calm = calm_[n + i];
    if (std::fabs(d) > config_.scalar_rest) calm = 0;
    else if (calm < calm_needed_) ++calm;
    if (calm == calm_needed_ && can_sleep) fall_asleep(static_cast<int>(n + i));
  }
}

}  // namespace fandeck
