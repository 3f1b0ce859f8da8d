// World: construction, particles, bodies, scalars, the constraint API, magic
// over time and measures. The step is in world_step.cpp, sleeping in
// world_sleep.cpp, the kernels under physics/kernel/.
#include "physics/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "physics/angle.h"

namespace fandeck {

void misuse(const char* what, const char* detail) {
#ifndef NDEBUG
  std::fprintf(stderr, "fandeck physics misuse: %s%s\n", what, detail);
  std::abort();
#else
  throw std::invalid_argument(std::string("fandeck physics misuse: ") + what + detail);
#endif
}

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
  config_.light_iterations = std::clamp(config_.light_iterations, 1, config_.iterations);
  if (!finite(config_.sleep_speed) || config_.sleep_speed < 0) config_.sleep_speed = 0;
  if (!finite(config_.scalar_rest) || config_.scalar_rest < 0) config_.scalar_rest = 0;
  if (!finite(config_.sleep_time) || config_.sleep_time < 0) config_.sleep_time = 0;
  calm_needed_ = static_cast<std::uint16_t>(std::clamp(std::ceil(config_.sleep_time / substep()), 1.0, 65000.0));
  decay_ = std::exp(-config_.damping_per_s * static_cast<float>(substep()));
  wake_all();
  for (std::size_t i = 0; i < stiff_.size(); ++i) coeffs_[i] = coefficients(stiff_[i], substep(), config_.iterations);
}

int World::stiffness_index(Stiffness s) {
  for (std::size_t i = 0; i < stiff_.size(); ++i)
    if (stiff_[i] == s) return static_cast<int>(i);
  if (stiff_.size() >= 65535) misuse("World: more than 65535 distinct stiffness settings");
  stiff_.push_back(s);
  coeffs_.push_back(coefficients(s, substep(), config_.iterations));
  return static_cast<int>(stiff_.size() - 1);
}

int World::particle(int i) const {
  if (!valid_particle(i)) misuse("World: particle out of range");
  return i;
}

int World::scalar_index(int s) const {
  if (s < 0 || s >= scalar_count()) misuse("World: scalar out of range");
  return s;
}

Extent World::extent() const { return {particle_count(), scalar_count(), body_count(), bodies_.data()}; }

// --- particles ---------------------------------------------------------------

int World::add_particle(glm::vec2 x, float inverse_mass) {
  if (!finite(x)) misuse("World::add_particle: position not finite");
  if (!finite(inverse_mass) || inverse_mass < 0) misuse("World::add_particle: inverse mass not >= 0");
  x_.push_back(x);
  xp_.push_back(x);
  rest_.push_back({0, 0});
  w_.push_back(inverse_mass);
  wk_.push_back(inverse_mass);
  riding_.push_back(0);
  const auto at = x_.size() - 1;  // particle nodes come before scalar nodes
  calm_.insert(calm_.begin() + static_cast<std::ptrdiff_t>(at), 0);
  asleep_.insert(asleep_.begin() + static_cast<std::ptrdiff_t>(at), 0);
  moving_.insert(moving_.begin() + static_cast<std::ptrdiff_t>(at), 0);
  if (inverse_mass > 0) ++awake_free_;
  adj_dirty_ = conds_stale_ = true;
  return particle_count() - 1;
}

void World::set_inverse_mass(int i, float w) {
  if (!finite(w) || w < 0) misuse("World::set_inverse_mass: not >= 0");
  const auto k = static_cast<std::size_t>(particle(i));
  if (riding_[k]) misuse("World::set_inverse_mass: the particle rides (its frame moves it)");
  if (w_[k] == 0 && w == 0) return;
  wake_particle(i);
  if (w_[k] == 0) ++awake_free_;
  if (w == 0) --awake_free_;
  const bool pinned_changed = (w_[k] == 0) != (w == 0);
  w_[k] = wk_[k] = w;
  if (pinned_changed) adj_dirty_ = true;  // a pin counts for no record's dormancy: recount
}

glm::vec2 World::velocity(int i) const {
  const auto k = static_cast<std::size_t>(particle(i));
  return (x_[k] - xp_[k]) / static_cast<float>(substep());
}

void World::set_position(int i, glm::vec2 to) {
  const auto k = static_cast<std::size_t>(particle(i));
  if (!finite(to)) return;  // data, not a programming error: ignored
  moved_pinned(i);
  wake_particle(i);
  x_[k] = glm::clamp(to, glm::vec2(-config_.limit), glm::vec2(config_.limit));
}

void World::set_velocity(int i, glm::vec2 v) {
  const auto k = static_cast<std::size_t>(particle(i));
  if (!finite(v)) return;
  const float len = glm::length(v);
  if (len > config_.max_speed) v *= config_.max_speed / len;
  wake_particle(i);
  xp_[k] = x_[k] - v * static_cast<float>(substep());
}

void World::teleport(int i, glm::vec2 to) {
  const auto k = static_cast<std::size_t>(particle(i));
  if (!finite(to)) return;
  to = glm::clamp(to, glm::vec2(-config_.limit), glm::vec2(config_.limit));
  moved_pinned(i);
  wake_particle(i);
  xp_[k] += to - x_[k];
  x_[k] = to;
}

// --- bodies --------------------------------------------------------------------

int World::add_body(std::span<const glm::vec2> xs, std::span<const float> ws) {
  if (xs.empty()) misuse("World::add_body: no particles");
  Body b{particle_count(), static_cast<std::int32_t>(xs.size())};
  for (std::size_t k = 0; k < xs.size(); ++k) add_particle(xs[k], k < ws.size() ? ws[k] : 1.0f);
  bodies_.push_back(b);
  // Rest shape in the body's own frame: origin at the first particle, +x
  // toward the second.
  const float a0 = b.count > 1 ? direction_angle(x_[b.first + 1] - x_[b.first]) : 0.0f;
  const glm::vec2 c{std::cos(-a0), std::sin(-a0)};
  for (int k = 0; k < b.count; ++k) {
    const glm::vec2 d = x_[b.first + k] - x_[b.first];
    rest_[b.first + k] = {c.x * d.x - c.y * d.y, c.y * d.x + c.x * d.y};
  }
  return body_count() - 1;
}

const Body& World::body(int b) const {
  if (b < 0 || b >= body_count()) misuse("World: body out of range");
  return bodies_[b];
}

glm::vec2 World::centre(int b) const {
  const Body& B = body(b);
  glm::vec2 sum{0, 0};
  float m = 0;
  for (int i = B.first; i < B.first + B.count; ++i) {
    const float mi = w_[i] > 0 ? 1 / w_[i] : 0;
    sum += mi * x_[i];
    m += mi;
  }
  return m > 0 ? sum / m : x_[B.first];
}

glm::vec2 World::posed(int b, int k, Pose p) const {
  const Body& B = body(b);
  if (k < 0 || k >= B.count) misuse("World::posed: no such particle in the body");
  const glm::vec2 r = rest_[B.first + k];
  const float c = std::cos(p.angle), s = std::sin(p.angle);
  return p.position + glm::vec2{c * r.x - s * r.y, s * r.x + c * r.y};
}

void World::place_body(int b, Pose p) {
  const Body& B = body(b);
  if (!finite(p.position) || !finite(p.angle)) return;
  for (int k = 0; k < B.count; ++k) {
    teleport(B.first + k, posed(b, k, p));
    xp_[B.first + k] = x_[B.first + k];
  }
}

void World::set_body_velocity(int b, glm::vec2 v) {
  const Body& B = body(b);
  for (int i = B.first; i < B.first + B.count; ++i) set_velocity(i, v);
}

// --- scalars and conditions ---------------------------------------------------------

int World::add_scalar(float value, float inverse_mass, float lo, float hi) {
  if (!finite(value) || !finite(inverse_mass) || inverse_mass < 0 || !finite(lo) || !finite(hi) || hi < lo)
    misuse("World::add_scalar: value, inverse mass or bounds not valid");
  value = std::clamp(value, lo, hi);
  s_lo_.push_back(lo);
  s_hi_.push_back(hi);
  s_.push_back(value);
  sp_.push_back(value);
  sw_.push_back(inverse_mass);
  swk_.push_back(inverse_mass);
  calm_.push_back(0);
  asleep_.push_back(0);
  moving_.push_back(0);
  if (inverse_mass > 0) ++awake_free_;
  adj_dirty_ = conds_stale_ = true;
  return scalar_count() - 1;
}

void World::set_scalar(int s, float v) {
  const auto k = static_cast<std::size_t>(scalar_index(s));
  if (!finite(v)) return;
  if (sw_[k] == 0 && sleepers_ > 0) wake_all();  // a pinned scalar moved by hand
  wake_scalar(s);
  sp_[k] += v - s_[k];
  s_[k] = v;
}

int World::add_condition(std::function<bool(const World&)> predicate) {
  if (!predicate) misuse("World::add_condition: no predicate");
  if (conds_.size() >= 32767) misuse("World::add_condition: too many conditions");
  conds_.push_back(std::move(predicate));
  cond_val_.push_back(1);
  cond_flip_.push_back(0);
  conds_stale_ = true;
  return static_cast<int>(conds_.size() - 1);
}

// --- constraints -----------------------------------------------------------------

bool World::valid(ConstraintId id) const {
  bool ok = false;
  const_cast<World*>(this)->for_kind(id.kind, [&](auto& v) {
    ok = id.index >= 0 && static_cast<std::size_t>(id.index) < v.size();
  });
  return ok;
}

void World::enable(ConstraintId id, bool on) {
  if (!valid(id)) misuse("World::enable: no such constraint");
  for_kind(id.kind, [&](auto& v) {
    auto& c = v[static_cast<std::size_t>(id.index)];
    if (c.head.enabled == on) return;
    c.head.enabled = on;
    active_dirty_ = true;
    wake_links(c);
  });
}

bool World::enabled(ConstraintId id) const {
  if (!valid(id)) misuse("World::enabled: no such constraint");
  bool on = false;
  const_cast<World*>(this)->for_kind(id.kind, [&](auto& v) { on = v[static_cast<std::size_t>(id.index)].head.enabled; });
  return on;
}

void World::set_stiffness(ConstraintId id, Stiffness s) {
  if (!valid(id)) misuse("World::set_stiffness: no such constraint");
  const auto k = static_cast<std::uint16_t>(stiffness_index(s));
  for_kind(id.kind, [&](auto& v) {
    auto& c = v[static_cast<std::size_t>(id.index)];
    c.head.stiffness = k;
    wake_links(c);
  });
}

void World::lighten(ConstraintId id, int condition) {
  if (!valid(id)) misuse("World::lighten: no such constraint");
  if (condition < 0 || condition >= static_cast<int>(conds_.size())) misuse("World::lighten: no such condition");
  for_kind(id.kind, [&](auto& v) {
    using C = typename std::decay_t<decltype(v)>::value_type;
    if (once_per_substep<C>()) misuse("World::lighten: a kind solved once a substep: ", C::kName);
    v[static_cast<std::size_t>(id.index)].head.light = static_cast<std::int16_t>(condition);
  });
  const auto c = static_cast<std::int16_t>(condition);
  if (std::find(light_conds_.begin(), light_conds_.end(), c) == light_conds_.end()) light_conds_.push_back(c);
  active_dirty_ = true;
}

int World::constraint_count() const {
  std::size_t n = 0;
  const_cast<World*>(this)->for_each_kind([&](auto& v) { n += v.size(); });
  return static_cast<int>(n);
}

// --- magic over time -------------------------------------------------------------

void World::fly(ConstraintId id, glm::vec2 goal, double duration_s) {
  Telekinesis& t = record<Telekinesis>(id);
  if (!finite(goal) || !finite(duration_s)) return;
  const double n = std::round(std::max(duration_s, 0.0) / substep());
  t.goal = goal;
  t.k0 = substeps_done();
  t.k1 = t.k0 + static_cast<std::int64_t>(std::min(n, 1e15));
  t.head.enabled = true;
  active_dirty_ = true;
  wake_links(t);
}

void World::morph(ConstraintId id, float target, double duration_s) {
  float from;
  if (id.kind == kind_of<Distance>()) {
    from = record<Distance>(id).rest;
    target = std::max(target, 0.0f);
  } else if (id.kind == kind_of<ShapeMatch>()) {
    from = record<ShapeMatch>(id).scale;
  } else {
    misuse("World::morph: only a Distance or a ShapeMatch morphs");
  }
  if (!finite(target) || !finite(duration_s)) return;
  const double n = std::round(std::max(duration_s, 0.0) / substep());
  std::erase_if(morphs_, [&](const Morph& m) { return m.id == id; });
  morphs_.push_back({id, from, target, substeps_done(), substeps_done() + static_cast<std::int64_t>(std::min(n, 1e15))});
}

void World::morph_body(int b, float factor, double duration_s) {
  const Body& B = body(b);
  if (!finite(factor)) return;
  auto inside = [&](int i) { return i >= B.first && i < B.first + B.count; };
  const auto& rods = store<Distance>();
  for (std::size_t i = 0; i < rods.size(); ++i)
    if (inside(rods[i].a) && inside(rods[i].b))
      morph({kind_of<Distance>(), static_cast<std::int32_t>(i)}, rods[i].rest * factor, duration_s);
  const auto& shapes = store<ShapeMatch>();
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].body == b)
      morph({kind_of<ShapeMatch>(), static_cast<std::int32_t>(i)}, shapes[i].scale * factor, duration_s);
}

// --- measures ----------------------------------------------------------------------

bool World::at_rest() const {
  const float eps = config_.sleep_speed * static_cast<float>(substep()), eps2 = eps * eps;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const glm::vec2 d = x_[i] - xp_[i];
    if (w_[i] > 0 && !asleep_[i] && d.x * d.x + d.y * d.y > eps2) return false;
  }
  for (std::size_t i = 0; i < s_.size(); ++i)
    if (sw_[i] > 0 && std::fabs(s_[i] - sp_[i]) > config_.scalar_rest) return false;
  return true;
}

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
    if (!finite(s_[i]) || !finite(sp_[i])) return false;
  return true;
}

}  // namespace fandeck
