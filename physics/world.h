// World: the UI physics engine (Jakobsen-style Verlet particles relaxed by an
// ordered list of position constraints, with XPBD stiffness).
//
// Units: screen pixels, seconds; x right, y down, so a positive angle is
// clockwise on screen. No gravity by default: the table is horizontal.
//
// Each step of 1/step_hz s is split into `substeps`; each substep
//   1. advances morphs (rest lengths or shapes changing over time),
//   2. Verlet-integrates every particle and scalar (velocity is x - x_prev),
//   3. evaluates the conditions once,
//   4. runs `iterations` sweeps over the constraints in creation order,
//   5. repairs anything non-finite and caps speeds (no NaN, bounded energy).
// Nothing reads a clock: time advances only through step()/advance_*(), and
// the same calls give bit-identical positions (fixed order, no unordered
// containers, floating-point contraction disabled for this library).
//
// Magic is just more constraints and deliberate writes to x / x_prev:
// teleport (move both: no velocity), set_velocity (move x_prev: a flick),
// Grab (a finger's super-strength grip), Telekinesis (arrive by a deadline),
// morph(), and lucky shots (judge_shot in physics/magic.h).
//
// Writing a new constraint takes a few lines: a function and a slot.
//
//   // Keep particle `p` within `radius` of `centre` (a soft circular fence).
//   struct Fence { int p; glm::vec2 centre; float radius; };
//   void fence(World& w, void* user, float k) {
//     auto& f = *static_cast<Fence*>(user);
//     glm::vec2 d = w.x(f.p) - f.centre;
//     float l = glm::length(d);
//     if (l > f.radius) w.x(f.p) -= k * (l - f.radius) / l * d;
//   }
//   Fence f{tip, {400, 300}, 250};
//   world.add(Custom{.fn = fence, .user = &f}, Stiffness::settle(0.2f));
//
// `k` is the per-iteration share of the constraint's stiffness for this
// substep (rate-invariant for spring settings; rigid gives 1).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <type_traits>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/constraint.h"
#include "physics/stiffness.h"

namespace fandeck {

struct WorldConfig {
  int step_hz = 120;           // fixed steps per second
  int substeps = 1;            // substeps per step
  int iterations = 4;          // relaxation sweeps per substep
  float damping_per_s = 0;     // velocity decays by e^(-damping t)
  glm::vec2 gravity{0, 0};     // px/s^2
  float max_speed = 20000;     // px/s; faster particles are slowed to this
  float limit = 1e6f;          // px; positions are clamped to [-limit, limit]
  float slop = 1e-4f;          // px; smaller rod errors are left alone
  bool symmetric = true;       // sweep long runs of one kind backward on odd
                               // iterations, so pushes travel both ways
  std::int64_t max_catch_up_steps = 120 * 60;  // advance_to skips beyond this
  // Rest: a particle slower than sleep_speed for sleep_time is frozen, and
  // geometric constraints whose particles all rest are skipped (Box2D's
  // sleeping, per particle). Anything that moves one wakes it at once.
  bool sleep = true;
  float sleep_speed = 0.5f;    // px/s
  float sleep_time = 0.25f;    // s
};

// A body: particles [first, first + count) and their rest shape.
struct Body {
  std::int32_t first = 0, count = 0;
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
  void configure(const WorldConfig& config);  // also re-derives stiffness

  // --- particles (inverse mass 0 = pinned) ---
  int add_particle(glm::vec2 x, float inverse_mass);
  int particle_count() const { return static_cast<int>(x_.size()); }
  glm::vec2& x(int i) { touch(i); return x_[i]; }  // writable access wakes the particle
  glm::vec2 x(int i) const { return x_[i]; }
  glm::vec2& x_prev(int i) { touch(i); return xp_[i]; }
  glm::vec2 x_prev(int i) const { return xp_[i]; }
  float inverse_mass(int i) const { return w_[i]; }
  void set_inverse_mass(int i, float w);
  glm::vec2 velocity(int i) const;            // px/s
  void set_velocity(int i, glm::vec2 v);      // moves x_prev: a release / flick
  void teleport(int i, glm::vec2 to);         // moves x and x_prev: no velocity
  bool valid_particle(int i) const { return i >= 0 && i < particle_count(); }
  bool resting(int i) const { return asleep_[i] != 0; }
  void wake(int i);
  void touch(int i) { if (asleep_[i]) rouse(i); }  // even a pinned particle
  bool at_rest() const;  // no particle faster than sleep_speed, no scalar moving

  // --- bodies ---
  int add_body(std::span<const glm::vec2> xs, std::span<const float> inverse_masses);
  int body_count() const { return static_cast<int>(bodies_.size()); }
  const Body& body(int b) const { return bodies_[b]; }
  glm::vec2 centre(int b) const;              // mass-weighted (free particles)
  float angle(int b) const;                   // first -> second, radians
  glm::vec2 rest_local(int i) const { return rest_[i]; }
  glm::vec2 posed(int b, int k, Pose p) const;  // particle k of body b at pose p
  void teleport_body(int b, glm::vec2 delta);
  void place_body(int b, Pose p);             // teleport to a pose, at rest
  void set_body_velocity(int b, glm::vec2 v);

  // --- custom scalar properties (e.g. the fan's open state) ---
  // A scalar may have hard bounds: constraints that push it stop there and
  // move their particles instead.
  int add_scalar(float value, float inverse_mass, float lo = -1e30f, float hi = 1e30f);
  float& scalar(int s) { return s_[s]; }
  float scalar(int s) const { return s_[s]; }
  float scalar_velocity(int s) const;         // per second
  void set_scalar(int s, float v);            // teleport: no velocity
  int scalar_count() const { return static_cast<int>(s_.size()); }

  // --- conditions: evaluated once per substep, shared by any constraints ---
  int add_condition(std::function<bool(const World&)> predicate);
  bool condition(int c) const { return c < 0 || cond_val_[c] != 0; }

  // --- constraints, solved in creation order ---
  template <class C>
  ConstraintId add(C c, Stiffness s = Stiffness::rigid(), int condition = -1);
  // Edit a record in place (wakes the particles it acts on). Unchecked id.
  template <class C>
  C& get(ConstraintId id) {
    wake_record(store<C>()[id.index]);
    if constexpr (kDormantKind<C> >= 0) adj_dirty_ = true;  // its particles may change
    return store<C>()[id.index];
  }
  template <class C>
  const C& get(ConstraintId id) const { return const_cast<World*>(this)->store<C>()[id.index]; }
  bool valid(ConstraintId id) const;          // refers to an existing record
  ConstraintHead& head(ConstraintId id);      // invalid id: a harmless dummy
  void enable(ConstraintId id, bool on);
  bool enabled(ConstraintId id) const { return valid(id) && const_cast<World*>(this)->head(id).enabled; }
  void set_stiffness(ConstraintId id, Stiffness s);
  void refresh(ConstraintId id);              // after editing an AngleRange's lo / hi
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
  std::int64_t clock_us() const { return clock_us_; }
  double time() const { return static_cast<double>(steps_) / config_.step_hz; }  // s
  double dt() const { return 1.0 / config_.step_hz; }
  double substep() const { return dt() / config_.substeps; }

  // --- measures ---
  double kinetic_energy() const;   // sum 1/2 m v^2 of free particles (mass * px^2/s^2)
  std::uint64_t hash() const;      // FNV-1a over every position bit
  bool all_finite() const;

 private:
  struct Run { ConstraintKind kind; std::int32_t begin, end; };
  struct Morph { ConstraintId id; float from, to; double t0, t1; };

  template <class C> std::vector<C>& store();
  // Geometric kinds whose records go dormant while all their particles rest:
  // a dormant record is skipped without being read (a bit per record), and a
  // particle that wakes rouses its records through the adjacency below.
  template <class C>
  static constexpr int kDormantKind = std::is_same_v<C, Distance>     ? 0
                                      : std::is_same_v<C, Pivot>      ? 1
                                      : std::is_same_v<C, AngleRange> ? 2
                                      : std::is_same_v<C, Bounds>     ? 3
                                                                      : -1;
  void rebuild_adjacency();
  void rouse(int i);     // a resting particle moves: wake it and its records (public via touch)
  void rouse_all();
  int stiffness_index(Stiffness s);
  void derive(AngleRange& c) const;
  template <class C> void wake_record(const C& c);
  void wake_constraint(ConstraintId id);
  void substep_once(double t_start);
  void integrate(float h);
  void sanitize(float h);
  void solve_run(const Run& r, bool first, bool reverse, bool odd, double t_start, double t_end);

  WorldConfig config_;
  std::vector<glm::vec2> x_, xp_, rest_;
  std::vector<float> w_;
  std::vector<std::uint16_t> calm_;    // substeps in a row below sleep_speed
  std::vector<std::uint8_t> asleep_;
  std::uint16_t calm_needed_ = 30;
  std::vector<std::uint32_t> adj_start_, adj_;  // particle -> (kind << 28 | index)
  std::vector<std::uint64_t> dormant_[4];
  bool adj_dirty_ = true;
  float decay_ = 1;
  std::vector<Body> bodies_;
  std::vector<float> s_, sp_, sw_, s_lo_, s_hi_;
  std::vector<std::function<bool(const World&)>> conds_;
  std::vector<std::uint8_t> cond_val_;
  std::vector<Stiffness> stiff_;
  std::vector<StiffnessCoeffs> coeffs_;
  std::vector<Run> runs_;
  std::vector<Morph> morphs_;

  std::vector<Distance> distance_;
  std::vector<Pivot> pivot_;
  std::vector<AngleRange> angle_;
  std::vector<Bounds> bounds_;
  std::vector<PointGoal> point_;
  std::vector<CentreGoal> centre_;
  std::vector<ShapeMatch> shape_;
  std::vector<ScalarGoal> scalar_goal_;
  std::vector<ScalarRange> scalar_range_;
  std::vector<Grab> grab_;
  std::vector<Telekinesis> tele_;
  std::vector<Custom> custom_;

  ConstraintHead dummy_;
  std::int64_t steps_ = 0;
  std::int64_t clock_us_ = 0;
};

template <class C>
std::vector<C>& World::store() {
  if constexpr (std::is_same_v<C, Distance>) return distance_;
  else if constexpr (std::is_same_v<C, Pivot>) return pivot_;
  else if constexpr (std::is_same_v<C, AngleRange>) return angle_;
  else if constexpr (std::is_same_v<C, Bounds>) return bounds_;
  else if constexpr (std::is_same_v<C, PointGoal>) return point_;
  else if constexpr (std::is_same_v<C, CentreGoal>) return centre_;
  else if constexpr (std::is_same_v<C, ShapeMatch>) return shape_;
  else if constexpr (std::is_same_v<C, ScalarGoal>) return scalar_goal_;
  else if constexpr (std::is_same_v<C, ScalarRange>) return scalar_range_;
  else if constexpr (std::is_same_v<C, Grab>) return grab_;
  else if constexpr (std::is_same_v<C, Telekinesis>) return tele_;
  else {
    static_assert(std::is_same_v<C, Custom>, "not a constraint record");
    return custom_;
  }
}

template <class C>
void World::wake_record(const C& c) {
  if constexpr (requires { c.a; c.b; }) { wake(c.a); wake(c.b); }
  if constexpr (requires { c.p; }) wake(c.p);
  if constexpr (requires { c.q; c.r0; c.r1; }) { wake(c.q); wake(c.r0); wake(c.r1); }
  if constexpr (requires { c.body; }) {
    if (c.body >= 0 && c.body < body_count())
      for (int i = 0; i < bodies_[c.body].count; ++i) wake(bodies_[c.body].first + i);
  }
}

template <class C>
constexpr ConstraintKind kind_of() {
  if constexpr (std::is_same_v<C, Distance>) return ConstraintKind::distance;
  else if constexpr (std::is_same_v<C, Pivot>) return ConstraintKind::pivot;
  else if constexpr (std::is_same_v<C, AngleRange>) return ConstraintKind::angle_range;
  else if constexpr (std::is_same_v<C, Bounds>) return ConstraintKind::bounds;
  else if constexpr (std::is_same_v<C, PointGoal>) return ConstraintKind::point_goal;
  else if constexpr (std::is_same_v<C, CentreGoal>) return ConstraintKind::centre_goal;
  else if constexpr (std::is_same_v<C, ShapeMatch>) return ConstraintKind::shape_match;
  else if constexpr (std::is_same_v<C, ScalarGoal>) return ConstraintKind::scalar_goal;
  else if constexpr (std::is_same_v<C, ScalarRange>) return ConstraintKind::scalar_range;
  else if constexpr (std::is_same_v<C, Grab>) return ConstraintKind::grab;
  else if constexpr (std::is_same_v<C, Telekinesis>) return ConstraintKind::telekinesis;
  else return ConstraintKind::custom;
}

// Checks indices (bad ones give an invalid id, nothing is added), then
// appends; a record of the same kind as the last one extends that run.
bool check_record(const World& w, const Distance& c);
bool check_record(const World& w, const Pivot& c);
bool check_record(const World& w, const AngleRange& c);
bool check_record(const World& w, const Bounds& c);
bool check_record(const World& w, const PointGoal& c);
bool check_record(const World& w, const CentreGoal& c);
bool check_record(const World& w, const ShapeMatch& c);
bool check_record(const World& w, const ScalarGoal& c);
bool check_record(const World& w, const ScalarRange& c);
bool check_record(const World& w, const Grab& c);
bool check_record(const World& w, const Telekinesis& c);
bool check_record(const World& w, const Custom& c);

template <class C>
ConstraintId World::add(C c, Stiffness s, int condition) {
  if (!check_record(*this, c)) return {};
  if (condition >= static_cast<int>(conds_.size())) condition = -1;
  c.head.stiffness = static_cast<std::uint16_t>(stiffness_index(s));
  c.head.condition = static_cast<std::int16_t>(condition);
  if constexpr (std::is_same_v<C, AngleRange>) derive(c);
  if constexpr (std::is_same_v<C, Pivot> || std::is_same_v<C, Grab>) {
    if (c.a == c.b) c.t = 0;
  }
  wake_record(c);
  adj_dirty_ = true;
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
