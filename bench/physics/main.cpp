// bench-physics: microseconds per step of N pivoted blades with angle limits,
// neighbour ordering and one active finger grab, on our engine and on Box2D
// 2.4 built the game-engine way (dynamic boxes on revolute joints at a static
// hub with angle limits, a mouse joint as the finger, 8 velocity / 3 position
// iterations, same step). Prints one JSON object.
//
// The finger sweeps an arc at 0.8 of a blade's length, at a steady 500 px/s,
// +-15 degrees about its blade's rest angle. Alongside the time: the grab lag
// (finger to grabbed point) and ordering violations of each rig (Box2D's rig
// has no ordering; that is the point of the comparison). `results` lets both
// rigs sleep; `awake_results` disables sleeping in both
// (b2World::SetAllowSleeping(false); WorldConfig::sleep = false).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <box2d/box2d.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "physics/angle.h"
#include "physics/magic.h"
#include "physics/world.h"

using namespace fandeck;

namespace {

constexpr float kLength = 200;       // px
constexpr float kWidth = 20;         // px
constexpr float kSpan = kPi * 5 / 3;  // blades spread over 300 degrees
constexpr float kLimit = 20 * kPi / 180;
constexpr float kSweep = 15 * kPi / 180;
constexpr float kSpeed = 500;        // px/s
constexpr float kGrabAt = 0.8f;
constexpr float kPxPerM = 100;       // Box2D works in metres
const glm::vec2 kHub{1000, 1000};

float rest_angle(int i, int n) { return kSpan * i / n; }

// The finger: constant speed along the arc, reversing at +-kSweep.
struct Finger {
  float centre, phase = 0;
  int dir = 1;
  glm::vec2 at() const { return kHub + kGrabAt * kLength * unit_at(centre + phase); }
  void advance(float dt) {
    phase += dir * kSpeed / (kGrabAt * kLength) * dt;
    if (phase > kSweep) phase = 2 * kSweep - phase, dir = -1;
    if (phase < -kSweep) phase = -2 * kSweep - phase, dir = 1;
  }
};

struct Quality {
  double lag_sum = 0, lag_max = 0;
  long samples = 0, inversions = 0, gap_violations = 0;
};

// --- our engine --------------------------------------------------------------
struct OurRig {
  World w;
  int hub = 0, n = 0, grabbed = 0;
  std::vector<int> tips;
  ConstraintId grip_slot;
  float min_delta = 0;
  Finger finger;

  explicit OurRig(int blades, bool sleep = true) : w([sleep] {
    WorldConfig c;
    c.sleep = sleep;
    return c;
  }()), n(blades) {
    hub = w.add_particle(kHub, 0);
    for (int i = 0; i < n; ++i) tips.push_back(w.add_particle(kHub + kLength * unit_at(rest_angle(i, n)), 1));
    // Creation order groups each kind into one long run.
    for (int i = 0; i < n; ++i) w.add(Distance{.a = hub, .b = tips[i], .rest = kLength});
    for (int i = 0; i < n; ++i)
      w.add(AngleRange{.p = hub, .q = tips[i], .lo = rest_angle(i, n) - kLimit, .hi = rest_angle(i, n) + kLimit});
    min_delta = 0.5f * kSpan / n;
    for (int i = 0; i + 1 < n; ++i)
      w.add(AngleRange{.p = hub, .q = tips[i + 1], .r0 = hub, .r1 = tips[i], .lo = min_delta, .hi = kPi, .shock = true});
    grip_slot = add_grip(w);
    grabbed = n / 2;
    finger.centre = rest_angle(grabbed, n);
    grip(w, grip_slot, hub, tips[grabbed], finger.at(), finger.at());
  }
  void step() {
    finger.advance(static_cast<float>(w.dt()));
    move_grip(w, grip_slot, finger.at());
    w.step();
  }
  float lag() const { return glm::length(gripped_point(w, grip_slot) - finger.at()); }
  float angle(int i) const { return direction_angle(w.x(tips[i]) - kHub); }
};

// --- Box2D 2.4 ---------------------------------------------------------------
b2Vec2 m(glm::vec2 p) { return {p.x / kPxPerM, p.y / kPxPerM}; }
glm::vec2 px(b2Vec2 p) { return {p.x * kPxPerM, p.y * kPxPerM}; }

struct Box2dRig {
  b2World world{b2Vec2(0, 0)};
  b2Body* hub = nullptr;
  std::vector<b2Body*> blades;
  b2MouseJoint* mouse = nullptr;
  int n = 0, grabbed = 0;
  float dt = 1.0f / 120;
  float min_delta = 0;
  b2Vec2 local_grab;
  Finger finger;

  Box2dRig(int blades_n, float step, bool sleep = true) : n(blades_n), dt(step) {
    world.SetAllowSleeping(sleep);
    b2BodyDef hd;
    hd.position = m(kHub);
    hub = world.CreateBody(&hd);
    for (int i = 0; i < n; ++i) {
      b2BodyDef bd;
      bd.type = b2_dynamicBody;
      bd.position = m(kHub);
      bd.angle = rest_angle(i, n);
      b2Body* b = world.CreateBody(&bd);
      b2PolygonShape box;
      box.SetAsBox(kLength / 2 / kPxPerM, kWidth / 2 / kPxPerM, b2Vec2(kLength / 2 / kPxPerM, 0), 0);
      b2FixtureDef fd;
      fd.shape = &box;
      fd.density = 1;
      fd.filter.groupIndex = -1;  // blades overlap at the hub: never collide
      b->CreateFixture(&fd);
      b2RevoluteJointDef jd;
      jd.Initialize(hub, b, m(kHub));
      jd.enableLimit = true;
      jd.lowerAngle = -kLimit;
      jd.upperAngle = kLimit;
      world.CreateJoint(&jd);
      blades.push_back(b);
    }
    min_delta = 0.5f * kSpan / n;
    grabbed = n / 2;
    finger.centre = rest_angle(grabbed, n);
    b2Body* g = blades[grabbed];
    local_grab = b2Vec2(kGrabAt * kLength / kPxPerM, 0);
    b2MouseJointDef md;  // as the 2.4 testbed sets it up
    md.bodyA = hub;
    md.bodyB = g;
    md.target = m(finger.at());
    md.maxForce = 1000.0f * g->GetMass();
    b2LinearStiffness(md.stiffness, md.damping, 5.0f, 0.7f, md.bodyA, md.bodyB);
    mouse = static_cast<b2MouseJoint*>(world.CreateJoint(&md));
    g->SetAwake(true);
  }
  void step() {
    finger.advance(dt);
    mouse->SetTarget(m(finger.at()));
    world.Step(dt, 8, 3);
  }
  float lag() const { return glm::length(px(blades[grabbed]->GetWorldPoint(local_grab)) - finger.at()); }
  float angle(int i) const { return direction_angle(px(blades[i]->GetWorldPoint(b2Vec2(1, 0))) - kHub); }
};

template <class Rig>
double time_steps(Rig& rig, int steps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) rig.step();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / steps;
}

// Untimed: 2 s of the same motion, measuring lag and ordering every step.
template <class Rig>
Quality measure(Rig& rig, int steps) {
  Quality q;
  for (int s = 0; s < steps; ++s) {
    rig.step();
    const double lag = rig.lag();
    q.lag_sum += lag;
    q.lag_max = std::max(q.lag_max, lag);
    ++q.samples;
    for (int i = 0; i + 1 < rig.n; ++i) {
      const float d = wrapped_difference(rig.angle(i + 1), rig.angle(i));
      if (d < 0) ++q.inversions;
      if (d < 0.99f * rig.min_delta) ++q.gap_violations;
    }
  }
  return q;
}

}  // namespace

int main() {
  const WorldConfig defaults;
  nlohmann::json out;
  out["engine"] = {{"step_hz", defaults.step_hz}, {"substeps", defaults.substeps},
                   {"iterations", defaults.iterations}, {"symmetric", defaults.symmetric}};
  out["box2d"] = {{"version", std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) +
                                  "." + std::to_string(b2_version.revision)},
                  {"velocity_iterations", 8}, {"position_iterations", 3}, {"sleeping", true},
                  {"mouse_joint_hz", 5.0}, {"mouse_joint_damping_ratio", 0.7}};
  out["rig"] = {{"blade_length_px", kLength}, {"span_deg", 300}, {"limit_deg", 20},
                {"min_delta", "half the rest spacing"}, {"finger_speed_px_s", kSpeed},
                {"finger_sweep_deg", 15}, {"repeats", 5}};
  const float dt = 1.0f / defaults.step_hz;
  for (int n : {10, 100, 1000, 10000}) {
    const int steps = std::max(60, 2000000 / (n + 100));
    double ours = 1e300, theirs = 1e300;
    OurRig a(n);
    Box2dRig b(n, dt);
    a.step();  // the first step is untimed (Box2D builds its contacts/islands)
    b.step();
    for (int r = 0; r < 5; ++r) {  // interleaved, keep the fastest run of each
      ours = std::min(ours, time_steps(a, steps));
      theirs = std::min(theirs, time_steps(b, steps));
    }
    OurRig qa(n);
    Box2dRig qb(n, dt);
    const Quality q1 = measure(qa, 2 * defaults.step_hz);
    const Quality q2 = measure(qb, 2 * defaults.step_hz);
    out["results"].push_back({
        {"blades", n},
        {"us_per_step", ours},
        {"box2d_us_per_step", theirs},
        {"ratio", ours / theirs},
        {"timed_steps", steps},
        {"constraints", a.w.constraint_count()},
        {"grab_lag_px", q1.lag_sum / q1.samples},
        {"box2d_grab_lag_px", q2.lag_sum / q2.samples},
        {"grab_lag_max_px", q1.lag_max},
        {"box2d_grab_lag_max_px", q2.lag_max},
        {"order_inversions", q1.inversions},
        {"box2d_order_inversions", q2.inversions},
        {"min_gap_violations", q1.gap_violations},
        {"box2d_min_gap_violations", q2.gap_violations},
        {"finite", qa.w.all_finite()},
    });
  }
  // Everything awake in both rigs: the cost while a whole fan moves.
  for (int n : {10, 100, 1000, 10000}) {
    const int steps = std::max(30, 1000000 / (n + 100));
    double ours = 1e300, theirs = 1e300;
    OurRig a(n, false);
    Box2dRig b(n, dt, false);
    a.step();
    b.step();
    for (int r = 0; r < 3; ++r) {
      ours = std::min(ours, time_steps(a, steps));
      theirs = std::min(theirs, time_steps(b, steps));
    }
    out["awake_results"].push_back(
        {{"blades", n}, {"us_per_step", ours}, {"box2d_us_per_step", theirs}, {"ratio", ours / theirs}, {"timed_steps", steps}});
  }
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
