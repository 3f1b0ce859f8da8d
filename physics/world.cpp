#include "physics/world.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "physics/angle.h"

namespace fandeck {

namespace {

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(float v) { return std::isfinite(v); }
bool finite(double v) { return std::isfinite(v); }

float smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return static_cast<float>(u * u * (3 - 2 * u));
}

// One XPBD row: error C, effective inverse mass W, dC = grad C . (x - x_prev).
// Returns the multiplier change; the caller moves particle i by w_i grad_i dl.
inline float row(const StiffnessCoeffs& k, float C, float W, float& lambda, float dC) {
  if (k.lerp) return -k.k * C / W;
  const float dl = (-C - k.a * W * lambda - k.gamma * dC) / (W * (1 + k.gamma + k.a));
  lambda += dl;
  return dl;
}

template <class F>
inline void sweep(std::int32_t b, std::int32_t e, bool reverse, F&& f) {
  if (reverse)
    for (std::int32_t i = e - 1; i >= b; --i) f(i);
  else
    for (std::int32_t i = b; i < e; ++i) f(i);
}

// As sweep(), skipping dormant records by their bit, 64 at a time when a
// whole word rests.
template <class F>
inline void sweep_awake(std::int32_t b, std::int32_t e, bool reverse, const std::uint64_t* bits, F&& f) {
  if (!reverse) {
    for (std::int32_t i = b; i < e;) {
      const std::uint64_t word = bits[i >> 6];
      if ((i & 63) == 0 && word == ~std::uint64_t(0) && i + 64 <= e) {
        i += 64;
        continue;
      }
      if (!((word >> (i & 63)) & 1)) f(i);
      ++i;
    }
  } else {
    for (std::int32_t i = e - 1; i >= b;) {
      const std::uint64_t word = bits[i >> 6];
      if ((i & 63) == 63 && word == ~std::uint64_t(0) && i - 63 >= b) {
        i -= 64;
        continue;
      }
      if (!((word >> (i & 63)) & 1)) f(i);
      --i;
    }
  }
}

}  // namespace

// --- validation of records -------------------------------------------------

bool check_record(const World& w, const Distance& c) {
  return w.valid_particle(c.a) && w.valid_particle(c.b) && finite(c.rest) && c.rest >= 0;
}
bool check_record(const World& w, const Pivot& c) {
  return w.valid_particle(c.p) && w.valid_particle(c.a) && w.valid_particle(c.b) && finite(c.t);
}
bool check_record(const World& w, const AngleRange& c) {
  const bool ref = (c.r0 < 0 && c.r1 < 0) || (w.valid_particle(c.r0) && w.valid_particle(c.r1));
  const bool sc = c.scalar < 0 || c.scalar < w.scalar_count();
  return w.valid_particle(c.p) && w.valid_particle(c.q) && ref && sc && finite(c.lo) &&
         finite(c.hi) && finite(c.lo_per_scalar) && finite(c.hi_per_scalar);
}
bool check_record(const World& w, const Bounds& c) {
  return w.valid_particle(c.p) && finite(c.lo) && finite(c.hi);
}
bool check_record(const World& w, const PointGoal& c) { return w.valid_particle(c.p) && finite(c.goal); }
bool check_record(const World& w, const CentreGoal& c) {
  return c.body >= 0 && c.body < w.body_count() && finite(c.goal);
}
bool check_record(const World& w, const ShapeMatch& c) {
  return c.body >= 0 && c.body < w.body_count() && finite(c.scale);
}
bool check_record(const World& w, const ScalarGoal& c) {
  return c.s >= 0 && c.s < w.scalar_count() && finite(c.goal);
}
bool check_record(const World& w, const ScalarRange& c) {
  return c.s >= 0 && c.s < w.scalar_count() && finite(c.lo) && finite(c.hi);
}
bool check_record(const World& w, const Grab& c) {
  return w.valid_particle(c.a) && w.valid_particle(c.b) && finite(c.t) && finite(c.offset) &&
         finite(c.target);
}
bool check_record(const World& w, const Telekinesis& c) {
  return w.valid_particle(c.p) && finite(c.goal) && finite(c.t0) && finite(c.t1);
}
bool check_record(const World&, const Custom& c) { return c.fn != nullptr; }

// --- construction ------------------------------------------------------------

World::World(WorldConfig config) {
  stiff_.push_back(Stiffness::rigid());
  coeffs_.push_back({});
  configure(config);
}

void World::configure(const WorldConfig& c) {
  config_ = c;
  config_.step_hz = std::clamp(config_.step_hz, 1, 100000);
  config_.substeps = std::clamp(config_.substeps, 1, 64);
  config_.iterations = std::clamp(config_.iterations, 1, 256);
  if (!finite(config_.damping_per_s) || config_.damping_per_s < 0) config_.damping_per_s = 0;
  if (!finite(config_.gravity)) config_.gravity = {0, 0};
  if (!finite(config_.max_speed) || config_.max_speed <= 0) config_.max_speed = 20000;
  if (!finite(config_.limit) || config_.limit <= 0) config_.limit = 1e6f;
  if (!finite(config_.slop) || config_.slop < 0) config_.slop = 0;
  config_.max_catch_up_steps = std::max<std::int64_t>(config_.max_catch_up_steps, 1);
  if (!finite(config_.sleep_speed) || config_.sleep_speed < 0) config_.sleep_speed = 0;
  if (!finite(config_.sleep_time) || config_.sleep_time < 0) config_.sleep_time = 0;
  calm_needed_ = static_cast<std::uint16_t>(
      std::clamp(std::ceil(config_.sleep_time / substep()), 1.0, 65000.0));
  decay_ = std::exp(-config_.damping_per_s * static_cast<float>(substep()));
  for (int i = 0; i < particle_count(); ++i) wake(i);
  for (std::size_t i = 0; i < stiff_.size(); ++i)
    coeffs_[i] = coefficients(stiff_[i], substep(), config_.iterations);
}

int World::stiffness_index(Stiffness s) {
  for (std::size_t i = 0; i < stiff_.size(); ++i)
    if (stiff_[i] == s) return static_cast<int>(i);
  if (stiff_.size() >= 65535) return 0;  // table full: rigid (documented limit)
  stiff_.push_back(s);
  coeffs_.push_back(coefficients(s, substep(), config_.iterations));
  return static_cast<int>(stiff_.size() - 1);
}

int World::add_particle(glm::vec2 x, float inverse_mass) {
  if (!finite(x)) x = {0, 0};
  if (!finite(inverse_mass) || inverse_mass < 0) inverse_mass = 0;
  x_.push_back(x);
  xp_.push_back(x);
  rest_.push_back({0, 0});
  w_.push_back(inverse_mass);
  calm_.push_back(0);
  asleep_.push_back(0);
  return particle_count() - 1;
}

void World::wake(int i) {
  // A pinned particle only matters when moved, and integrate() notices that.
  if (!valid_particle(i) || w_[i] == 0) return;
  calm_[i] = 0;
  if (asleep_[i]) rouse(i);
}

void World::rouse(int i) {
  asleep_[i] = 0;
  calm_[i] = 0;
  if (adj_dirty_) return;  // the rebuild clears every dormant bit anyway
  for (std::uint32_t k = adj_start_[i]; k < adj_start_[i + 1]; ++k) {
    const std::uint32_t kind = adj_[k] >> 28, index = adj_[k] & 0x0fffffffu;
    std::uint64_t& word = dormant_[kind][index >> 6];
    const std::uint64_t bit = std::uint64_t(1) << (index & 63);
    if (!(word & bit)) continue;
    word &= ~bit;
    ConstraintHead& h = kind == 0   ? distance_[index].head
                        : kind == 1 ? pivot_[index].head
                        : kind == 2 ? angle_[index].head
                                    : bounds_[index].head;
    h.lambda = h.lambda_y = 0;  // it missed this substep's start
  }
}

void World::rouse_all() {
  std::fill(asleep_.begin(), asleep_.end(), 0);
  std::fill(calm_.begin(), calm_.end(), 0);
  for (auto& d : dormant_) std::fill(d.begin(), d.end(), 0);
}

void World::rebuild_adjacency() {
  const std::size_t n = x_.size();
  adj_start_.assign(n + 1, 0);
  auto each = [&](auto&& visit) {
    for (std::size_t i = 0; i < distance_.size(); ++i)
      visit(0u, i, distance_[i].a), visit(0u, i, distance_[i].b);
    for (std::size_t i = 0; i < pivot_.size(); ++i)
      visit(1u, i, pivot_[i].p), visit(1u, i, pivot_[i].a), visit(1u, i, pivot_[i].b);
    for (std::size_t i = 0; i < angle_.size(); ++i) {
      visit(2u, i, angle_[i].p), visit(2u, i, angle_[i].q);
      visit(2u, i, angle_[i].r0), visit(2u, i, angle_[i].r1);
    }
    for (std::size_t i = 0; i < bounds_.size(); ++i) visit(3u, i, bounds_[i].p);
  };
  each([&](std::uint32_t, std::size_t, std::int32_t p) {
    if (p >= 0 && static_cast<std::size_t>(p) < n) ++adj_start_[p + 1];
  });
  for (std::size_t i = 0; i < n; ++i) adj_start_[i + 1] += adj_start_[i];
  adj_.assign(adj_start_[n], 0);
  std::vector<std::uint32_t> fill(adj_start_.begin(), adj_start_.end() - 1);
  each([&](std::uint32_t kind, std::size_t i, std::int32_t p) {
    if (p >= 0 && static_cast<std::size_t>(p) < n)
      adj_[fill[p]++] = kind << 28 | static_cast<std::uint32_t>(i);
  });
  dormant_[0].assign((distance_.size() + 63) / 64, 0);
  dormant_[1].assign((pivot_.size() + 63) / 64, 0);
  dormant_[2].assign((angle_.size() + 63) / 64, 0);
  dormant_[3].assign((bounds_.size() + 63) / 64, 0);
  adj_dirty_ = false;
}

bool World::at_rest() const {
  const float eps = config_.sleep_speed * static_cast<float>(substep()), eps2 = eps * eps;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const glm::vec2 d = x_[i] - xp_[i];
    if (w_[i] > 0 && !asleep_[i] && d.x * d.x + d.y * d.y > eps2) return false;
  }
  for (std::size_t i = 0; i < s_.size(); ++i)
    if (sw_[i] > 0 && std::fabs(s_[i] - sp_[i]) > 1e-6f) return false;
  return true;
}

void World::enable(ConstraintId id, bool on) {
  if (!valid(id)) return;
  head(id).enabled = on;
  wake_constraint(id);
}

void World::wake_constraint(ConstraintId id) {
  if (!valid(id)) return;
  switch (id.kind) {
    case ConstraintKind::distance: wake_record(distance_[id.index]); break;
    case ConstraintKind::pivot: wake_record(pivot_[id.index]); break;
    case ConstraintKind::angle_range: wake_record(angle_[id.index]); break;
    case ConstraintKind::bounds: wake_record(bounds_[id.index]); break;
    case ConstraintKind::point_goal: wake_record(point_[id.index]); break;
    case ConstraintKind::centre_goal: wake_record(centre_[id.index]); break;
    case ConstraintKind::shape_match: wake_record(shape_[id.index]); break;
    case ConstraintKind::grab: wake_record(grab_[id.index]); break;
    case ConstraintKind::telekinesis: wake_record(tele_[id.index]); break;
    default: break;
  }
}

void World::set_inverse_mass(int i, float w) {
  if (valid_particle(i) && finite(w) && w >= 0) w_[i] = w, wake(i);
}

glm::vec2 World::velocity(int i) const {
  return (x_[i] - xp_[i]) / static_cast<float>(substep());
}

void World::set_velocity(int i, glm::vec2 v) {
  if (!valid_particle(i) || !finite(v)) return;
  const float vmax = config_.max_speed;
  const float len = glm::length(v);
  if (len > vmax) v *= vmax / len;
  xp_[i] = x_[i] - v * static_cast<float>(substep());
  wake(i);
}

void World::teleport(int i, glm::vec2 to) {
  if (!valid_particle(i) || !finite(to)) return;
  to = glm::clamp(to, glm::vec2(-config_.limit), glm::vec2(config_.limit));
  xp_[i] += to - x_[i];
  x_[i] = to;
  wake(i);
}

int World::add_body(std::span<const glm::vec2> xs, std::span<const float> ws) {
  if (xs.empty()) return -1;
  Body b{particle_count(), static_cast<std::int32_t>(xs.size())};
  for (std::size_t k = 0; k < xs.size(); ++k)
    add_particle(xs[k], k < ws.size() ? ws[k] : 1.0f);
  bodies_.push_back(b);
  const int id = body_count() - 1;
  // Rest shape in the body's own frame: origin at the first particle, +x
  // toward the second.
  const float a0 = b.count > 1 ? angle(id) : 0.0f;
  const glm::vec2 c{std::cos(-a0), std::sin(-a0)};
  for (int k = 0; k < b.count; ++k) {
    const glm::vec2 d = x_[b.first + k] - x_[b.first];
    rest_[b.first + k] = {c.x * d.x - c.y * d.y, c.y * d.x + c.x * d.y};
  }
  return id;
}

glm::vec2 World::centre(int b) const {
  const Body& B = bodies_[b];
  glm::vec2 sum{0, 0};
  float m = 0;
  for (int i = B.first; i < B.first + B.count; ++i) {
    const float mi = w_[i] > 0 ? 1 / w_[i] : 0;
    sum += mi * x_[i];
    m += mi;
  }
  if (m <= 0) return x_[B.first];
  return sum / m;
}

float World::angle(int b) const {
  const Body& B = bodies_[b];
  if (B.count < 2) return 0;
  return direction_angle(x_[B.first + 1] - x_[B.first]);
}

glm::vec2 World::posed(int b, int k, Pose p) const {
  const glm::vec2 r = rest_[bodies_[b].first + k];
  const float c = std::cos(p.angle), s = std::sin(p.angle);
  return p.position + glm::vec2{c * r.x - s * r.y, s * r.x + c * r.y};
}

void World::teleport_body(int b, glm::vec2 delta) {
  if (b < 0 || b >= body_count() || !finite(delta)) return;
  const Body& B = bodies_[b];
  for (int i = B.first; i < B.first + B.count; ++i) teleport(i, x_[i] + delta);
}

void World::place_body(int b, Pose p) {
  if (b < 0 || b >= body_count() || !finite(p.position) || !finite(p.angle)) return;
  const Body& B = bodies_[b];
  for (int k = 0; k < B.count; ++k) {
    teleport(B.first + k, posed(b, k, p));
    xp_[B.first + k] = x_[B.first + k];
  }
}

void World::set_body_velocity(int b, glm::vec2 v) {
  if (b < 0 || b >= body_count()) return;
  const Body& B = bodies_[b];
  for (int i = B.first; i < B.first + B.count; ++i) set_velocity(i, v);
}

int World::add_scalar(float value, float inverse_mass, float lo, float hi) {
  if (!finite(value)) value = 0;
  if (!finite(inverse_mass) || inverse_mass < 0) inverse_mass = 0;
  if (!finite(lo) || !finite(hi) || hi < lo) lo = -1e30f, hi = 1e30f;
  value = std::clamp(value, lo, hi);
  s_lo_.push_back(lo);
  s_hi_.push_back(hi);
  s_.push_back(value);
  sp_.push_back(value);
  sw_.push_back(inverse_mass);
  return scalar_count() - 1;
}

float World::scalar_velocity(int s) const {
  return (s_[s] - sp_[s]) / static_cast<float>(substep());
}

void World::set_scalar(int s, float v) {
  if (s < 0 || s >= scalar_count() || !finite(v)) return;
  sp_[s] += v - s_[s];
  s_[s] = v;
}

int World::add_condition(std::function<bool(const World&)> predicate) {
  if (!predicate || conds_.size() >= 32767) return -1;
  conds_.push_back(std::move(predicate));
  cond_val_.push_back(1);
  return static_cast<int>(conds_.size() - 1);
}

bool World::valid(ConstraintId id) const {
  if (id.index < 0) return false;
  const auto n = static_cast<std::size_t>(id.index);
  switch (id.kind) {
    case ConstraintKind::distance: return n < distance_.size();
    case ConstraintKind::pivot: return n < pivot_.size();
    case ConstraintKind::angle_range: return n < angle_.size();
    case ConstraintKind::bounds: return n < bounds_.size();
    case ConstraintKind::point_goal: return n < point_.size();
    case ConstraintKind::centre_goal: return n < centre_.size();
    case ConstraintKind::shape_match: return n < shape_.size();
    case ConstraintKind::scalar_goal: return n < scalar_goal_.size();
    case ConstraintKind::scalar_range: return n < scalar_range_.size();
    case ConstraintKind::grab: return n < grab_.size();
    case ConstraintKind::telekinesis: return n < tele_.size();
    case ConstraintKind::custom: return n < custom_.size();
  }
  return false;
}

ConstraintHead& World::head(ConstraintId id) {
  if (!valid(id)) {
    dummy_ = {};
    return dummy_;
  }
  switch (id.kind) {
    case ConstraintKind::distance: return distance_[id.index].head;
    case ConstraintKind::pivot: return pivot_[id.index].head;
    case ConstraintKind::angle_range: return angle_[id.index].head;
    case ConstraintKind::bounds: return bounds_[id.index].head;
    case ConstraintKind::point_goal: return point_[id.index].head;
    case ConstraintKind::centre_goal: return centre_[id.index].head;
    case ConstraintKind::shape_match: return shape_[id.index].head;
    case ConstraintKind::scalar_goal: return scalar_goal_[id.index].head;
    case ConstraintKind::scalar_range: return scalar_range_[id.index].head;
    case ConstraintKind::grab: return grab_[id.index].head;
    case ConstraintKind::telekinesis: return tele_[id.index].head;
    case ConstraintKind::custom: break;
  }
  return custom_[id.index].head;
}

void World::set_stiffness(ConstraintId id, Stiffness s) {
  if (!valid(id)) return;
  head(id).stiffness = static_cast<std::uint16_t>(stiffness_index(s));
  wake_constraint(id);
}

void World::derive(AngleRange& c) const {
  if (c.hi < c.lo) std::swap(c.lo, c.hi);
  const float mid = 0.5f * (c.lo + c.hi);
  const float half = std::min(0.5f * (c.hi - c.lo), kPi);
  c.cos_mid = std::cos(mid);
  c.sin_mid = std::sin(mid);
  c.wide = half > 0.5f * kPi;
  const float sh = std::sin(c.wide ? kPi - half : half);
  c.sin2_half = sh * sh;
  c.cos_lo = std::cos(c.lo);
  c.sin_lo = std::sin(c.lo);
  c.cos_hi = std::cos(c.hi);
  c.sin_hi = std::sin(c.hi);
}

void World::refresh(ConstraintId id) {
  if (id.kind == ConstraintKind::angle_range && valid(id)) {
    derive(angle_[id.index]);
    wake_record(angle_[id.index]);
  }
}

int World::constraint_count() const {
  return static_cast<int>(distance_.size() + pivot_.size() + angle_.size() + bounds_.size() +
                          point_.size() + centre_.size() + shape_.size() + scalar_goal_.size() +
                          scalar_range_.size() + grab_.size() + tele_.size() + custom_.size());
}

// --- magic over time ---------------------------------------------------------

void World::fly(ConstraintId id, glm::vec2 goal, double duration_s) {
  if (id.kind != ConstraintKind::telekinesis || !valid(id) || !finite(goal) || !finite(duration_s))
    return;
  Telekinesis& t = tele_[id.index];
  t.goal = goal;
  t.t0 = time();
  t.t1 = time() + std::max(duration_s, 0.0);
  t.head.enabled = true;
}

void World::morph(ConstraintId id, float target, double duration_s) {
  if (!finite(target) || !finite(duration_s) || id.index < 0) return;
  float from;
  if (id.kind == ConstraintKind::distance && id.index < static_cast<int>(distance_.size()))
    from = distance_[id.index].rest, target = std::max(target, 0.0f);
  else if (id.kind == ConstraintKind::shape_match && id.index < static_cast<int>(shape_.size()))
    from = shape_[id.index].scale;
  else
    return;
  std::erase_if(morphs_, [&](const Morph& m) { return m.id == id; });
  morphs_.push_back({id, from, target, time(), time() + std::max(duration_s, 0.0)});
}

void World::morph_body(int b, float factor, double duration_s) {
  if (b < 0 || b >= body_count() || !finite(factor)) return;
  const Body& B = bodies_[b];
  auto inside = [&](int i) { return i >= B.first && i < B.first + B.count; };
  for (std::size_t i = 0; i < distance_.size(); ++i)
    if (inside(distance_[i].a) && inside(distance_[i].b))
      morph({ConstraintKind::distance, static_cast<std::int32_t>(i)}, distance_[i].rest * factor,
            duration_s);
  for (std::size_t i = 0; i < shape_.size(); ++i)
    if (shape_[i].body == b)
      morph({ConstraintKind::shape_match, static_cast<std::int32_t>(i)}, shape_[i].scale * factor,
            duration_s);
}

// --- time --------------------------------------------------------------------

void World::step() {
  const double h = substep();
  const double t = time();
  for (int k = 0; k < config_.substeps; ++k) substep_once(t + k * h);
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
  if (target - steps_ > config_.max_catch_up_steps)
    steps_ = target - config_.max_catch_up_steps;  // a stall: skip, don't spiral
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

void World::substep_once(double t_start) {
  if (adj_dirty_) rebuild_adjacency();
  const double h = substep();
  const double t_end = t_start + h;
  for (auto it = morphs_.begin(); it != morphs_.end();) {
    const double u = it->t1 > it->t0 ? (t_end - it->t0) / (it->t1 - it->t0) : 1.0;
    const float v = it->from + (it->to - it->from) * smoothstep(u);
    if (it->id.kind == ConstraintKind::distance)
      distance_[it->id.index].rest = v;
    else
      shape_[it->id.index].scale = v;
    wake_constraint(it->id);
    it = u >= 1 ? morphs_.erase(it) : it + 1;
  }
  integrate(static_cast<float>(h));
  bool changed = false;
  for (std::size_t c = 0; c < conds_.size(); ++c) {
    const std::uint8_t v = conds_[c](*this) ? 1 : 0;
    changed |= v != cond_val_[c];
    cond_val_[c] = v;
  }
  if (changed) rouse_all();  // constraints came or went: nothing rests on the old set
  for (int it = 0; it < config_.iterations; ++it) {
    const bool reverse = config_.symmetric && (it & 1);
    for (const Run& r : runs_)
      solve_run(r, it == 0, reverse && r.end - r.begin > 1, (it & 1) != 0, t_start, t_end);
  }
  sanitize(static_cast<float>(h));
}

void World::integrate(float h) {
  const float decay = decay_;
  const glm::vec2 g = config_.gravity * (h * h);
  const bool sleep = config_.sleep;
  const std::size_t n = x_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (asleep_[i] && sleep) continue;  // frozen until something moves it (and rouses it)
    const glm::vec2 x = x_[i];
    if (w_[i] == 0) {
      xp_[i] = x;
      continue;
    }
    x_[i] = x + (x - xp_[i]) * decay + g;
    xp_[i] = x;
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const float s = s_[i];
    if (sw_[i] == 0) {
      sp_[i] = s;
      continue;
    }
    s_[i] = s + (s - sp_[i]) * decay;
    sp_[i] = s;
  }
}

void World::sanitize(float h) {
  const float vmax = config_.max_speed * h;
  const float lim = config_.limit;
  const float eps = config_.sleep_speed * h, eps2 = eps * eps;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (asleep_[i]) continue;  // nothing moved it (a move would have roused it)
    glm::vec2 x = x_[i], xp = xp_[i];
    if (!finite(xp)) xp = finite(x) ? x : glm::vec2{0, 0};
    if (!finite(x)) x = xp;
    x = glm::clamp(x, glm::vec2(-lim), glm::vec2(lim));
    const glm::vec2 d = x - xp;
    const float d2 = d.x * d.x + d.y * d.y;
    if (!(d2 <= vmax * vmax)) xp = x - d * (vmax / std::sqrt(d2));
    if (d2 <= eps2) {
      if (calm_[i] < calm_needed_) ++calm_[i];
      if (calm_[i] == calm_needed_ && config_.sleep && !asleep_[i]) {
        asleep_[i] = 1;
        xp = x;  // frozen exactly: no creeping drift
      }
    } else {
      calm_[i] = 0;
      asleep_[i] = 0;
    }
    x_[i] = x;
    xp_[i] = xp;
  }
  for (std::size_t i = 0; i < s_.size(); ++i) {
    if (!finite(sp_[i])) sp_[i] = finite(s_[i]) ? s_[i] : 0;
    if (!finite(s_[i])) s_[i] = sp_[i];
    s_[i] = std::clamp(s_[i], std::max(-lim, s_lo_[i]), std::min(lim, s_hi_[i]));
    const float d = s_[i] - sp_[i];
    if (std::fabs(d) > vmax) sp_[i] = s_[i] - (d > 0 ? vmax : -vmax);
  }
}

// --- the kernels ---------------------------------------------------------------

void World::solve_run(const Run& r, bool first, bool reverse, bool odd, double t_start, double t_end) {
  glm::vec2* const x = x_.data();
  const glm::vec2* const xp = xp_.data();
  const float* const w = w_.data();
  const StiffnessCoeffs* const K = coeffs_.data();
  const std::uint8_t* const cv = cond_val_.data();
  auto active = [cv](ConstraintHead& h, bool first) {
    if (first) h.lambda = h.lambda_y = 0;
    return h.enabled && (h.condition < 0 || cv[h.condition]);
  };
  const float slop = config_.slop;
  std::uint8_t* const sl = asleep_.data();  // read: skip resting; write 0: moved
  auto moved = [this, sl, w](std::int32_t i) {  // pinned particles did not move
    if (w[i] > 0 && sl[i]) rouse(i);
  };
  auto rest = [](std::vector<std::uint64_t>& bits, std::int32_t i) {
    bits[i >> 6] |= std::uint64_t(1) << (i & 63);
  };

  switch (r.kind) {
    case ConstraintKind::distance:
      sweep_awake(r.begin, r.end, reverse, dormant_[0].data(), [&](std::int32_t i) {
        Distance& c = distance_[i];
        if (!active(c.head, first)) return;
        if (sl[c.a] & sl[c.b]) return rest(dormant_[0], i);
        const glm::vec2 d = x[c.b] - x[c.a];
        const float l2 = d.x * d.x + d.y * d.y, rr = c.rest * c.rest;
        switch (c.mode) {
          case DistanceMode::equal:
            if (std::fabs(l2 - rr) <= 2 * c.rest * slop + slop * slop) return;
            break;
          case DistanceMode::at_least: if (l2 >= rr) return; break;
          case DistanceMode::at_most: if (l2 <= rr) return; break;
        }
        const float wa = w[c.a], wb = w[c.b], W = wa + wb;
        if (!(W > 0)) return;
        const float l = std::sqrt(l2);
        const glm::vec2 n = l > 1e-12f ? d / l : glm::vec2{1, 0};
        const StiffnessCoeffs& k = K[c.head.stiffness];
        const float dC = k.gamma != 0 ? glm::dot(n, (x[c.b] - xp[c.b]) - (x[c.a] - xp[c.a])) : 0;
        const float dl = row(k, l - c.rest, W, c.head.lambda, dC);
        x[c.a] -= (wa * dl) * n;
        x[c.b] += (wb * dl) * n;
        moved(c.a), moved(c.b);
      });
      break;

    case ConstraintKind::pivot:
      sweep_awake(r.begin, r.end, reverse, dormant_[1].data(), [&](std::int32_t i) {
        Pivot& c = pivot_[i];
        if (!active(c.head, first)) return;
        if (sl[c.p] & sl[c.a] & sl[c.b]) return rest(dormant_[1], i);
        const float t = c.t, s = 1 - t;
        const glm::vec2 C = x[c.p] - (s * x[c.a] + t * x[c.b]);
        if (C.x * C.x + C.y * C.y <= slop * slop) return;
        const float W = w[c.p] + w[c.a] * s * s + w[c.b] * t * t;
        if (!(W > 0)) return;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        glm::vec2 dC{0, 0};
        if (k.gamma != 0) dC = (x[c.p] - xp[c.p]) - s * (x[c.a] - xp[c.a]) - t * (x[c.b] - xp[c.b]);
        const glm::vec2 dl{row(k, C.x, W, c.head.lambda, dC.x), row(k, C.y, W, c.head.lambda_y, dC.y)};
        x[c.p] += w[c.p] * dl;
        x[c.a] -= (w[c.a] * s) * dl;
        if (c.b != c.a) x[c.b] -= (w[c.b] * t) * dl;
        moved(c.p), moved(c.a), moved(c.b);
      });
      break;

    case ConstraintKind::angle_range:
      sweep_awake(r.begin, r.end, reverse, dormant_[2].data(), [&](std::int32_t i) {
        AngleRange& c = angle_[i];
        if (!active(c.head, first)) return;
        if (c.scalar < 0 && (sl[c.p] & sl[c.q]) && (c.r0 < 0 || (sl[c.r0] & sl[c.r1])))
          return rest(dormant_[2], i);
        const glm::vec2 u = x[c.q] - x[c.p];
        const glm::vec2 rv = c.r0 < 0 ? glm::vec2{1, 0} : x[c.r1] - x[c.r0];
        const float uu = u.x * u.x + u.y * u.y, rr = rv.x * rv.x + rv.y * rv.y;
        if (!(uu > 1e-12f) || !(rr > 1e-12f)) return;
        float C, gs = 0;
        if (c.scalar < 0) {
          // Containment by products only; the angle itself only when violated.
          const glm::vec2 rm{c.cos_mid * rv.x - c.sin_mid * rv.y, c.sin_mid * rv.x + c.cos_mid * rv.y};
          const float cs = rm.x * u.x + rm.y * u.y, sn = rm.x * u.y - rm.y * u.x;
          const float nn = uu * rr;
          const bool inside = c.wide ? !(cs < 0 && sn * sn < c.sin2_half * nn)
                                     : (cs >= 0 && sn * sn <= c.sin2_half * nn);
          if (inside) return;
          // Outside: measure from the nearer bound, where the pseudo-angle is
          // accurate (it is the sine of a small angle).
          const bool above = sn > 0;
          const float cb = above ? c.cos_hi : c.cos_lo, sb = above ? c.sin_hi : c.sin_lo;
          const glm::vec2 rb{cb * rv.x - sb * rv.y, sb * rv.x + cb * rv.y};
          const float inv = 1 / std::sqrt(nn);
          C = pseudo_angle((rb.x * u.y - rb.y * u.x) * inv, (rb.x * u.x + rb.y * u.y) * inv);
          if (above ? C < 0 : C > 0) return;  // rounding at the boundary
        } else {
          const float th = std::atan2(cross(rv, u), glm::dot(rv, u));
          const float sv = s_[c.scalar];
          float lo = c.lo + c.lo_per_scalar * sv, hi = c.hi + c.hi_per_scalar * sv;
          if (hi < lo) hi = lo;
          const float half = std::min(0.5f * (hi - lo), kPi);
          const float d = wrapped_difference(th, 0.5f * (lo + hi));
          if (std::fabs(d) <= half) return;
          C = d > 0 ? d - half : d + half;
          gs = d > 0 ? -c.hi_per_scalar : -c.lo_per_scalar;
        }
        if (std::fabs(C) * std::sqrt(uu) <= slop) return;  // within slop at the tip
        const glm::vec2 gu = perp(u) / uu;
        const glm::vec2 gr = c.r0 < 0 ? glm::vec2{0, 0} : perp(rv) / rr;
        float wp = c.hinged ? 0 : w[c.p], wq = w[c.q];
        float wr0 = c.r0 < 0 || c.hinged ? 0 : w[c.r0], wr1 = c.r0 < 0 ? 0 : w[c.r1];
        const float ws = c.scalar < 0 || !c.push_scalar ? 0 : sw_[c.scalar];
        const float Wu = (wp + wq) / uu, Wr = c.r0 < 0 ? 0 : (wr0 + wr1) / rr;
        float W = Wu + Wr + ws * gs * gs;
        // The side met first in this sweep holds, unless the other is far
        // heavier (a gripped blade): then mass decides.
        if (c.shock && Wu > 0 && Wr > 0 && Wu < 4 * Wr && Wr < 4 * Wu) {
          if (odd) wp = wq = 0, W -= Wu;
          else wr0 = wr1 = 0, W -= Wr;
        }
        if (!(W > 0)) return;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        float dC = 0;
        if (k.gamma != 0) {
          dC = glm::dot(gu, (x[c.q] - xp[c.q]) - (x[c.p] - xp[c.p]));
          if (c.r0 >= 0) dC -= glm::dot(gr, (x[c.r1] - xp[c.r1]) - (x[c.r0] - xp[c.r0]));
          if (c.scalar >= 0) dC += gs * (s_[c.scalar] - sp_[c.scalar]);
        }
        float dl = row(k, C, W, c.head.lambda, dC);
        if (ws > 0) {
          float& sv = s_[c.scalar];
          const float want = sv + ws * gs * dl;
          const float got = std::clamp(want, s_lo_[c.scalar], s_hi_[c.scalar]);
          if (got != want) {  // the scalar is at its bound: the rest moves the particles
            const float Wp = W - ws * gs * gs;
            const float rest = C + gs * (got - sv);
            sv = got;
            if (!(Wp > 0)) return;
            float fresh = 0;
            dl = row(k, rest, Wp, fresh, dC);
          } else {
            sv = want;
          }
        }
        x[c.q] += (wq * dl) * gu;
        x[c.p] -= (wp * dl) * gu;
        if (c.r0 >= 0) {
          x[c.r1] -= (wr1 * dl) * gr;
          x[c.r0] += (wr0 * dl) * gr;
          moved(c.r0), moved(c.r1);
        }
        moved(c.p), moved(c.q);
      });
      break;

    case ConstraintKind::bounds:
      sweep_awake(r.begin, r.end, reverse, dormant_[3].data(), [&](std::int32_t i) {
        Bounds& c = bounds_[i];
        if (!active(c.head, first)) return;
        if (sl[c.p]) return rest(dormant_[3], i);
        const glm::vec2 p = x[c.p];
        const glm::vec2 C = p - glm::clamp(p, c.lo, c.hi);
        if (C.x == 0 && C.y == 0) return;
        const float W = w[c.p];
        if (!(W > 0)) return;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        const glm::vec2 v = p - xp[c.p];
        float lx = 0, ly = 0;  // an inequality: no memory between iterations
        x[c.p] += W * glm::vec2{C.x != 0 ? row(k, C.x, W, lx, v.x) : 0, C.y != 0 ? row(k, C.y, W, ly, v.y) : 0};
        moved(c.p);
      });
      break;

    case ConstraintKind::point_goal:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        PointGoal& c = point_[i];
        if (!active(c.head, first)) return;
        const float W = w[c.p];
        if (!(W > 0)) return;
        const glm::vec2 C = x[c.p] - c.goal, v = x[c.p] - xp[c.p];
        if (C.x * C.x + C.y * C.y <= slop * slop) return;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        x[c.p] += W * glm::vec2{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
        moved(c.p);
      });
      break;

    case ConstraintKind::centre_goal:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        CentreGoal& c = centre_[i];
        if (!active(c.head, first)) return;
        const Body& B = bodies_[c.body];
        glm::vec2 sum{0, 0}, vel{0, 0};
        float M = 0;
        for (int j = B.first; j < B.first + B.count; ++j) {
          if (!(w[j] > 0)) continue;
          const float m = 1 / w[j];
          sum += m * x[j];
          vel += m * (x[j] - xp[j]);
          M += m;
        }
        if (!(M > 0)) return;
        const glm::vec2 C = sum / M - c.goal, v = vel / M;
        if (C.x * C.x + C.y * C.y <= slop * slop) return;
        const float W = 1 / M;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        const glm::vec2 shift = W * glm::vec2{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
        for (int j = B.first; j < B.first + B.count; ++j)
          if (w[j] > 0) x[j] += shift, moved(j);
      });
      break;

    case ConstraintKind::shape_match:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        ShapeMatch& c = shape_[i];
        if (!active(c.head, first)) return;
        const Body& B = bodies_[c.body];
        auto mass = [&](int j) { return w[j] > 0 ? 1 / w[j] : 1e9f; };
        glm::vec2 xc{0, 0}, qc{0, 0};
        float M = 0;
        for (int j = B.first; j < B.first + B.count; ++j) {
          const float m = mass(j);
          xc += m * x[j];
          qc += m * rest_[j];
          M += m;
        }
        xc /= M;
        qc /= M;
        // 2-D polar decomposition: the best rotation is the direction of
        // (sum m p.q, sum m q x p). No trigonometry.
        float a = 0, b = 0;
        for (int j = B.first; j < B.first + B.count; ++j) {
          const glm::vec2 p = x[j] - xc, q = rest_[j] - qc;
          a += mass(j) * glm::dot(p, q);
          b += mass(j) * cross(q, p);
        }
        const float len = std::sqrt(a * a + b * b);
        const float cs = len > 0 ? a / len : 1, sn = len > 0 ? b / len : 0;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        for (int j = B.first; j < B.first + B.count; ++j) {
          if (!(w[j] > 0)) continue;
          const glm::vec2 q = c.scale * (rest_[j] - qc);
          const glm::vec2 g = xc + glm::vec2{cs * q.x - sn * q.y, sn * q.x + cs * q.y};
          const glm::vec2 C = x[j] - g, v = x[j] - xp[j];
          float lx = 0, ly = 0;
          x[j] += w[j] * glm::vec2{row(k, C.x, w[j], lx, v.x), row(k, C.y, w[j], ly, v.y)};
          moved(j);
        }
      });
      break;

    case ConstraintKind::scalar_goal:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        ScalarGoal& c = scalar_goal_[i];
        if (!active(c.head, first)) return;
        const float W = sw_[c.s];
        if (!(W > 0) || std::fabs(s_[c.s] - c.goal) <= 1e-6f) return;
        s_[c.s] += W * row(K[c.head.stiffness], s_[c.s] - c.goal, W, c.head.lambda, s_[c.s] - sp_[c.s]);
      });
      break;

    case ConstraintKind::scalar_range:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        ScalarRange& c = scalar_range_[i];
        if (!active(c.head, first)) return;
        const float W = sw_[c.s], v = s_[c.s];
        const float C = v < c.lo ? v - c.lo : (v > c.hi ? v - c.hi : 0);
        if (C == 0) return;
        if (!(W > 0)) {
          s_[c.s] -= C;  // a pinned scalar is simply clamped
          return;
        }
        float l = 0;
        s_[c.s] += W * row(K[c.head.stiffness], C, W, l, v - sp_[c.s]);
      });
      break;

    case ConstraintKind::grab:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        Grab& c = grab_[i];
        if (!active(c.head, first)) return;
        const float t = c.t, s = 1 - t;
        const float wa = c.hinged ? 0 : w[c.a], wb = c.b != c.a ? w[c.b] : 0;
        const float W = wa * s * s + wb * t * t;
        if (!(W > 1e-12f)) return;
        glm::vec2 m = s * x[c.a] + t * x[c.b];
        if (c.offset != 0) {
          const glm::vec2 d = x[c.b] - x[c.a];
          const float l2 = d.x * d.x + d.y * d.y;
          if (l2 > 1e-12f) m += (c.offset / std::sqrt(l2)) * perp(d);
        }
        const glm::vec2 C = m - c.target;
        const StiffnessCoeffs& k = K[c.head.stiffness];
        glm::vec2 v{0, 0};
        if (k.gamma != 0) v = s * (x[c.a] - xp[c.a]) + t * (x[c.b] - xp[c.b]);
        const glm::vec2 dl{row(k, C.x, W, c.head.lambda, v.x), row(k, C.y, W, c.head.lambda_y, v.y)};
        x[c.a] += (wa * s) * dl;
        if (c.b != c.a) x[c.b] += (wb * t) * dl;
        moved(c.a), moved(c.b);
      });
      break;

    case ConstraintKind::telekinesis:
      if (!first) break;  // once per substep: it plans the substep's motion
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        Telekinesis& c = tele_[i];
        if (!active(c.head, first) || !(w[c.p] > 0)) return;
        const double span = c.t1 - c.t0;
        const double u0 = span > 0 ? (t_start - c.t0) / span : 1.0;
        const double u1 = span > 0 ? (t_end - c.t0) / span : 1.0;
        const glm::vec2 start = xp[c.p];
        moved(c.p);
        if (u1 >= 1) {  // arrived: at rest on the goal
          x[c.p] = c.goal;
          xp_[c.p] = c.goal;
          return;
        }
        const float s0 = smoothstep(u0), s1 = smoothstep(u1);
        const float f = 1 - s0 > 1e-6f ? (s1 - s0) / (1 - s0) : 1.0f;
        x[c.p] = start + f * (c.goal - start);
      });
      break;

    case ConstraintKind::custom:
      sweep(r.begin, r.end, reverse, [&](std::int32_t i) {
        Custom& c = custom_[i];
        if (!active(c.head, first)) return;
        c.fn(*this, c.user, K[c.head.stiffness].k);
        rouse_all();  // it may have moved anything
      });
      break;
  }
}

// --- measures ------------------------------------------------------------------

double World::kinetic_energy() const {
  const double h = substep();
  double e = 0;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!(w_[i] > 0)) continue;
    const glm::dvec2 v = glm::dvec2(x_[i] - xp_[i]) / h;
    e += 0.5 / w_[i] * (v.x * v.x + v.y * v.y);
  }
  return e;
}

std::uint64_t World::hash() const {
  std::uint64_t hsh = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) hsh = (hsh ^ b[i]) * 1099511628211ull;
  };
  mix(x_.data(), x_.size() * sizeof(glm::vec2));
  mix(xp_.data(), xp_.size() * sizeof(glm::vec2));
  mix(s_.data(), s_.size() * sizeof(float));
  mix(sp_.data(), sp_.size() * sizeof(float));
  return hsh;
}

bool World::all_finite() const {
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (!finite(x_[i]) || !finite(xp_[i])) return false;
  for (std::size_t i = 0; i < s_.size(); ++i)
    if (!std::isfinite(s_[i]) || !std::isfinite(sp_[i])) return false;
  return true;
}

}  // namespace fandeck
