// World: the UI physics engine (Jakobsen-style Verlet particles relaxed by an
// ordered list of position constraints, with XPBD stiffness).
//
// Units: screen pixels, seconds; x right, y down, so a positive angle is
// clockwise on screen. No gravity by default: the table is horizontal.
//
// Each step of 1/step_hz s is split into `substeps`; each substep
//   1. advances morphs (rest lengths or shapes changing over time),
//   2. Verlet-integrates every awake particle and scalar (velocity is x - x_prev),
//   3. evaluates the conditions once (while everything sleeps, only when
//      something they may read can have changed: see conditions_changed),
//   4. runs `iterations` sweeps over the constraints in creation order
//      (solved from lists kept between steps, ordered by level: the same
//      bits as creation order, see world_order.cpp),
//   5. repairs anything non-finite and caps speeds (no NaN, bounded energy).
// Nothing reads a clock: time advances only through step()/advance_*(), and
// the same calls give bit-identical positions (fixed order, no unordered
// containers, floating-point contraction disabled for this library).
//
// Sleeping: a particle (or scalar) that has moved less than sleep_speed (a
// scalar: scalar_rest per substep) for sleep_time is frozen exactly
// (x_prev = x) and becomes immovable to the constraints around it, so its
// awake neighbours settle against it instead of creeping; constraints whose
// particles all sleep are skipped. It wakes when a constraint it shares with
// a moving particle acts, or on any write (teleport, velocity, mass, an
// edited, enabled or added constraint, a condition that changes). A
// sleeping world stepped is bit-identical to one that was not stepped: timed
// magic counts substeps from its own start.
//
// Each constraint kind is a header under physics/kernel/ (record, check,
// links, projection), listed in physics/kinds.h. Magic is just more
// constraints and deliberate writes: teleport (move both x and x_prev: no
// velocity), set_velocity (move x_prev: a flick), Grab (a finger's grip),
// Telekinesis (arrive by a deadline), morph(), and lucky shots (physics/magic.h).
//
// Misuse (an out-of-range particle, a NaN rest length, an id of another
// kind) is reported at once through misuse() (physics/maths.h).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/constraint.h"
#include "physics/kinds.h"
#include "physics/stiffness.h"

namespace fandeck {

struct WorldConfig {
  int step_hz = 120;           // fixed steps per second
  int substeps = 1;            // substeps per step
  int iterations = 4;          // relaxation sweeps per substep
  int light_iterations = 4;    // of them, those that solve lightened records (see lighten)
  float damping_per_s = 0;     // velocity decays by e^(-damping t)
  glm::vec2 gravity{0, 0};     // px/s^2
  float max_speed = 20000;     // px/s; faster particles are slowed to this
  float limit = 1e6f;          // px; positions are clamped to [-limit, limit]
  float slop = 1e-4f;          // px; smaller rod errors are left alone
  bool symmetric = true;       // sweep long runs of one kind backward on odd
                               // iterations, so pushes travel both ways
  std::int64_t max_catch_up_steps = 120 * 60;  // advance_to skips beyond this
  bool sleep = true;           // resting particles sleep (see above)
  float sleep_speed = 0.5f;    // px/s: a particle slower than this is at rest
  float scalar_rest = 1e-6f;   // a scalar changing less than this per substep is at rest
  float sleep_time = 0.25f;    // s
  friend bool operator==(const WorldConfig&, const WorldConfig&) = default;
};

// Where a body is: its first particle's position and the angle of the
// direction first -> second (radians).
struct Pose {
  glm::vec2 position{0, 0};
  float angle = 0;
};

class World {
 public:
  explicit World(WorldConfig config = {});

  const WorldConfig& config() const { return config_; }
  void configure(const WorldConfig& config);  // also re-derives stiffness; wakes all

  // --- particles (inverse mass 0 = pinned) ---
  int add_particle(glm::vec2 x, float inverse_mass);
  int particle_count() const { return static_cast<int>(x_.size()); }
  bool valid_particle(int i) const { return i >= 0 && i < particle_count(); }
  glm::vec2 x(int i) const { return x_[particle(i)]; }
  glm::vec2 velocity(int i) const;            // px/s
  float inverse_mass(int i) const { return w_[particle(i)]; }
  void set_inverse_mass(int i, float w);
  void set_position(int i, glm::vec2 to);     // moves x only: the move becomes velocity
  void set_velocity(int i, glm::vec2 v);      // moves x_prev: a release / flick
  void teleport(int i, glm::vec2 to);         // moves x and x_prev: no velocity
  bool asleep(int i) const { return asleep_[static_cast<std::size_t>(particle(i))] != 0; }

  // --- bodies ---
  int add_body(std::span<const glm::vec2> xs, std::span<const float> inverse_masses);
  int body_count() const { return static_cast<int>(bodies_.size()); }
  const Body& body(int b) const;
  glm::vec2 centre(int b) const;              // mass-weighted (free particles)
  glm::vec2 posed(int b, int k, Pose p) const;  // particle k of body b at pose p
  void place_body(int b, Pose p);             // teleport to a pose, at rest
  void set_body_velocity(int b, glm::vec2 v);

  // --- custom scalar properties (e.g. the fan's open state) ---
  // A scalar may have hard bounds: constraints that push it stop there and
  // move their particles instead.
  int add_scalar(float value, float inverse_mass, float lo = -1e30f, float hi = 1e30f);
  int scalar_count() const { return static_cast<int>(s_.size()); }
  float scalar(int s) const { return s_[scalar_index(s)]; }
  void set_scalar(int s, float v);            // teleport: no velocity

  // --- conditions: evaluated once per substep, shared by any constraints ---
  // While anything is awake they are read every substep. While everything
  // sleeps they are read again only after a write to the world (any call
  // that wakes, edits, enables or adds) or a substep, so an idle step costs
  // nothing: a predicate that reads state outside the world (its owner's
  // flags) or the clock must be followed by conditions_changed() whenever
  // that changes.
  int add_condition(std::function<bool(const World&)> predicate);
  void conditions_changed() { conds_stale_ = true; }  // re-read them before the next step
  // How many times the conditions have been read: predicates that share a
  // costly fact may keep it for one reading (nothing changes during one).
  std::uint64_t readings() const { return readings_; }

  // --- riders: particles carried rigidly by two others (world_ride.cpp) ---
  // While `condition` holds, free particle p is not simulated: after each
  // substep it is put at x_a + u e + v perp(e) (e = x_b - x_a, (u, v) =
  // local), its x_prev likewise from the frame's, so it moves with the
  // frame's velocity; it does not weigh on the frame (world_ride.cpp says
  // why). To the constraints it is a sleeper: those on riders alone rest;
  // those that also link simulated particles must be off under the same
  // condition (the caller's). It gets on at the end of a substep in which
  // the condition holds, and off as the conditions are read, going on from
  // where the frame took it, at that velocity.
  int add_rider(int p, int a, int b, glm::vec2 local, int condition);
  bool riding(int rider) const;

  // --- constraints, solved in creation order ---
  template <class C>
  ConstraintId add(C c, Stiffness s = Stiffness::rigid(), int condition = -1);
  // Edit a record in place: wakes what it acts on, before and after the edit
  // (derived fields are re-derived before the next step).
  template <class C>
  C& get(ConstraintId id);
  template <class C>
  const C& get(ConstraintId id) const { return const_cast<World*>(this)->record<C>(id); }
  bool valid(ConstraintId id) const;          // refers to an existing record
  void enable(ConstraintId id, bool on);
  bool enabled(ConstraintId id) const;
  void set_stiffness(ConstraintId id, Stiffness s);
  // While `condition` holds, the record is solved in the last
  // WorldConfig::light_iterations sweeps of a substep only: a part that may
  // lag (a folded family while its fan opens) costs less, and still has the
  // last word on its own links.
  void lighten(ConstraintId id, int condition);
  int constraint_count() const;

  // --- magic over time ---
  // Start telekinesis: the constraint's particle arrives at goal in duration_s.
  void fly(ConstraintId telekinesis, glm::vec2 goal, double duration_s);
  // Change a Distance's rest length or a ShapeMatch's scale to target over
  // duration_s (eased); the body reshapes under its other constraints.
  void morph(ConstraintId id, float target, double duration_s);
  // Morph every rod inside body b and its shape match by `factor`.
  void morph_body(int b, float factor, double duration_s);

  // --- time (only from the caller) ---
  void step();                                  // one fixed step
  std::int64_t advance_to_us(std::int64_t t_us);  // steps until floor(t * hz) done
  // The same, calling after_step() after each step (magic that reacts to arrivals).
  std::int64_t advance_to_us(std::int64_t t_us, const std::function<void()>& after_step);
  std::int64_t advance_us(std::int64_t dt_us);    // relative; chunking-independent
  std::int64_t steps() const { return steps_; }
  std::int64_t substeps_done() const { return steps_ * config_.substeps; }
  std::int64_t clock_us() const { return clock_us_; }
  double time() const { return static_cast<double>(steps_) / config_.step_hz; }  // s
  double dt() const { return 1.0 / config_.step_hz; }

  // --- measures ---
  bool at_rest() const;  // no awake particle faster than sleep_speed, no scalar past scalar_rest
  bool asleep() const { return awake_free_ == 0; }  // everything sleeps: a step costs nothing
  double kinetic_energy() const;   // sum 1/2 m v^2 of free particles (mass * px^2/s^2)
  std::uint64_t hash() const;      // FNV-1a over every position bit
  bool all_finite() const;
  // Non-finite positions or scalars the step has repaired, since creation
  // (a soak counts them: none should ever be needed).
  std::int64_t repairs() const { return repairs_; }

 private:
  // A run: records [begin, end) of one kind, consecutive in creation order.
  struct Run { ConstraintKind kind; std::int32_t begin, end; };
  // Records of one kind that a sweep solves back to back: a schedule's
  // indices [begin, end).
  struct Batch { ConstraintKind kind; std::int32_t begin, end; };
  // One sweep direction's solve order (see world_order.cpp): `listed` holds
  // every enabled record whose condition holds, by level; `active` is it less
  // the dormant records.
  // `light`: `active` less the lightened records whose condition holds.
  struct Schedule {
    std::vector<std::int32_t> listed, active, light;
    std::vector<Batch> listed_batches, active_batches, light_batches;
  };
  struct Leveled { std::int32_t level; ConstraintKind kind; std::int32_t index; };
  struct Morph { ConstraintId id; float from, to; std::int64_t k0, k1; };
  struct Waker;
  struct Dormancy;
  struct Leveller;

  double substep() const { return dt() / config_.substeps; }
  int particle(int i) const;      // i, or misuse
  int scalar_index(int s) const;  // s, or misuse
  Extent extent() const;
  template <class C> std::vector<C>& store() { return std::get<std::vector<C>>(stores_); }
  template <class C> C& record(ConstraintId id);
  template <class F> void for_kind(ConstraintKind k, F&& f);
  template <class F> void for_each_kind(F&& f);
  template <class C> void wake_links(const C& c);
  // A hash of what a record links and writes, its enabled flag and condition:
  // an edit that changes it changes the adjacency or the solve lists.
  template <class C> std::uint64_t links_print(const C& c) const;
  void wake_record(ConstraintId id);
  void wake_particle(int i);
  void wake_scalar(int s);
  void wake_all();
  void moved_pinned(int i);
  struct Rider;
  void rides_off();
  void rides_on();
  void place(const Rider& r);
  void place_riders();
  void wake_flipped();
  void rouse(int node);  // node: particle, or particle_count() + scalar
  void fall_asleep(int node);
  void rebuild_adjacency();
  void propagate_wake();
  int stiffness_index(Stiffness s);
  void after_edits();
  bool evaluate_conditions();
  void substep_once(std::int64_t n);
  void advance_morphs(std::int64_t n);
  void integrate(float h);
  void sanitize(float h);
  void solve(std::int64_t n, int sweep, bool odd);
  void build_listed();
  void list_schedule(Schedule& sc, bool backward, const Extent& e);
  void emit_by_level(Schedule& sc, std::int32_t levels);
  void build_active();
  void filter_dormant(Schedule& sc);
  void filter_light(Schedule& sc);
  void count_sleep(std::size_t node, int d_awake, int d_asleep);
  void count_all_sleep();
  template <class C>
  void solve_batch(std::vector<C>& v, const std::int32_t* from, const std::int32_t* to, bool first, const Solve& s);

  WorldConfig config_;
  std::vector<glm::vec2> x_, xp_, rest_;
  std::vector<float> w_;
  std::vector<Body> bodies_;
  std::vector<float> s_, sp_, sw_, s_lo_, s_hi_;
  std::vector<std::function<bool(const World&)>> conds_;
  std::vector<std::uint8_t> cond_val_, cond_flip_;  // value; changed at the last reading
  bool conds_stale_ = true;  // something a condition may read changed since they were read
  std::uint64_t readings_ = 0;
  std::vector<Stiffness> stiff_;
  std::vector<StiffnessCoeffs> coeffs_;
  Kinds::Stores stores_;
  std::vector<Run> runs_;
  // The records a substep solves: enabled, condition true, not dormant, in
  // batches by level (forward sweeps, then backward ones). Rebuilt only when
  // one of those can have changed (an add, edit, enable, flight, condition
  // change, sleep or wake), so the sweeps run over plain index lists instead
  // of testing every record. The active lists are filtered again whenever a
  // node falls asleep or wakes (per record counts of its free nodes awake and
  // asleep make that a pass over bytes, not over the records' links).
  std::array<Schedule, 2> sched_;
  std::vector<std::int16_t> light_conds_;  // the light conditions, each once
  bool light_on_ = false;                  // one of them holds: the light lists are in use
  bool active_dirty_ = true, sleep_changed_ = true;
  std::vector<std::int32_t> rec_awake_, rec_asleep_;  // per record (kind_base_ + index)
  std::vector<std::uint8_t> rec_dormant_;             // awake 0, asleep > 0: not solved
  std::array<std::int32_t, Kinds::size + 1> kind_base_{};
  // build_listed's scratch: per node the highest level that read / wrote it
  // in the schedule being listed (valid where lv_gen_ is its generation).
  std::vector<std::int32_t> lv_read_, lv_write_, lv_count_;
  std::vector<Leveled> lv_items_, lv_sorted_;
  std::vector<std::uint32_t> lv_gen_;
  std::uint32_t lv_generation_ = 0;
  std::vector<Morph> morphs_;
  struct Edit { ConstraintId id; std::uint64_t links; };
  std::vector<Edit> edits_;  // edited since the last step: re-derive, wake

  // Sleeping, per node (particles, then scalars): substeps in a row at rest,
  // asleep, moving this substep. A sleeping node is immovable to constraints
  // (wk_ = 0) until a moving neighbour or a write wakes it; a record whose
  // nodes all sleep is dormant: left out of the active lists.
  std::vector<std::uint16_t> calm_;
  std::vector<std::uint8_t> asleep_, moving_;
  std::vector<float> wk_, swk_;            // inverse masses the kernels see
  std::vector<std::uint32_t> adj_start_, adj_;  // node -> (kind << 24 | index)
  std::uint16_t calm_needed_ = 30;
  int sleepers_ = 0, awake_free_ = 0;      // nodes asleep; free nodes awake
  bool adj_dirty_ = true;
  float decay_ = 1;

  // Riders (see add_rider), and whether each particle rides now.
  struct Rider { std::int32_t p, a, b; glm::vec2 local; std::int16_t condition; bool on; };
  std::vector<Rider> riders_;
  std::vector<std::int16_t> ride_conds_;  // the riders' conditions, each once
  std::vector<std::uint8_t> riding_;

  std::int64_t steps_ = 0;
  std::int64_t repairs_ = 0;
  std::int64_t clock_us_ = 0;
};

// --- templates ------------------------------------------------------------------

struct World::Waker {
  World* w;
  void particle(int i) const { w->wake_particle(i); }
  void scalar(int s) const { w->wake_scalar(s); }
  void everything() const { w->wake_all(); }
};

template <class F>
void World::for_kind(ConstraintKind k, F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((k == I ? (f(std::get<I>(stores_)), 0) : 0), ...);
  }(std::make_index_sequence<Kinds::size>{});
}

template <class F>
void World::for_each_kind(F&& f) {
  std::apply([&](auto&... v) { (f(v), ...); }, stores_);
}

template <class C>
C& World::record(ConstraintId id) {
  auto& v = store<C>();
  if (id.kind != kind_of<C>() || id.index < 0 || static_cast<std::size_t>(id.index) >= v.size())
    misuse("World::get: no such constraint of kind ", C::kName);
  return v[static_cast<std::size_t>(id.index)];
}

template <class C>
void World::wake_links(const C& c) {
  links(c, extent(), Waker{this});
}

template <class C>
std::uint64_t World::links_print(const C& c) const {
  struct Print {
    std::uint64_t h = 1469598103934665603ull;
    void particle(int i) { h = (h ^ static_cast<std::uint32_t>(i)) * 1099511628211ull; }
    void scalar(int s) { h = (h ^ (0x80000000u | static_cast<std::uint32_t>(s))) * 1099511628211ull; }
    void everything() { h ^= 1; }
  } p;
  links(c, extent(), p);
  p.h ^= 2;  // then what it writes, and whether it is solved at all
  writes_of(c, extent(), p);
  p.particle(c.head.enabled ? 1 : 0), p.particle(c.head.condition);
  return p.h;
}

template <class C>
C& World::get(ConstraintId id) {
  C& c = record<C>(id);
  wake_links(c);
  conditions_changed();  // a predicate may read the record
  edits_.push_back({id, links_print(c)});
  return c;
}

template <class C>
ConstraintId World::add(C c, Stiffness s, int condition) {
  if (const char* why = check(c, extent())) misuse(C::kName, why);
  if (condition < -1 || condition >= static_cast<int>(conds_.size()))
    misuse(C::kName, ": no such condition");
  c.head.stiffness = static_cast<std::uint16_t>(stiffness_index(s));
  c.head.condition = static_cast<std::int16_t>(condition);
  prepare_record(c);
  wake_links(c);
  conditions_changed();
  adj_dirty_ = active_dirty_ = true;
  auto& v = store<C>();
  const auto index = static_cast<std::int32_t>(v.size());
  v.push_back(c);
  constexpr ConstraintKind k = kind_of<C>();
  if (!runs_.empty() && runs_.back().kind == k && runs_.back().end == index)
    ++runs_.back().end;
  else
    runs_.push_back({k, index, index + 1});
  return {k, index};
}

}  // namespace fandeck
