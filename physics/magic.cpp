#include "physics/magic.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "physics/angle.h"

namespace fandeck {

ConstraintId add_grip(World& w, Stiffness s, int condition) {
  if (w.particle_count() == 0) return {};
  Grab g;
  g.head.enabled = false;
  return w.add(g, s, condition);
}

bool grip(World& w, ConstraintId slot, int a, int b, glm::vec2 touch, glm::vec2 finger, bool hinged) {
  if (slot.kind != kind_of<Grab>() || !w.valid(slot) || !w.valid_particle(a) ||
      !w.valid_particle(b) || !finite(touch) || !finite(finger))
    return false;
  Grab& g = w.get<Grab>(slot);
  g.a = a;
  g.b = b;
  g.t = 0;
  g.offset = 0;
  g.hold = GrabHold::free;
  const glm::vec2 d = w.x(b) - w.x(a);
  const float l2 = glm::dot(d, d);
  if (a != b && l2 > 1e-12f) {
    g.t = std::clamp(glm::dot(touch - w.x(a), d) / l2, 0.0f, 1.0f);
    g.offset = cross(d, touch - w.x(a)) / std::sqrt(l2);
  }
  // A grip at a pinned or hinged point cannot turn anything: slide to where it can.
  if ((w.inverse_mass(a) == 0 || hinged) && a != b) g.t = std::max(g.t, 0.05f);
  g.hold = hinged && a != b ? GrabHold::swing : GrabHold::free;
  g.target = finger;
  g.head.enabled = true;
  return true;
}

void move_grip(World& w, ConstraintId slot, glm::vec2 finger) {
  if (slot.kind != kind_of<Grab>() || !w.valid(slot) || !finite(finger)) return;
  w.get<Grab>(slot).target = finger;
}

glm::vec2 gripped_point(const World& w, ConstraintId slot) {
  if (slot.kind != kind_of<Grab>() || !w.valid(slot)) return {0, 0};
  return grab_point(w.get<Grab>(slot), [&w](std::int32_t i) { return w.x(i); });
}

void release_grip(World& w, ConstraintId slot, glm::vec2 velocity) {
  if (slot.kind != kind_of<Grab>() || !w.valid(slot)) return;
  Grab& g = w.get<Grab>(slot);
  if (!g.head.enabled) return;
  g.head.enabled = false;
  if (!finite(velocity)) return;
  const float t = g.t, s = 1 - t;
  const float wa = g.hold != GrabHold::free ? 0 : w.inverse_mass(g.a), wb = g.b != g.a ? w.inverse_mass(g.b) : 0;
  const float W = wa * s * s + wb * t * t;
  if (!(W > 1e-12f)) return;
  const glm::vec2 va = w.velocity(g.a), vb = w.velocity(g.b);
  const glm::vec2 dv = (velocity - (s * va + t * vb)) / W;  // same weights as the grip
  w.set_velocity(g.a, va + (wa * s) * dv);
  if (g.b != g.a) w.set_velocity(g.b, vb + (wb * t) * dv);
}

Flight add_flight(World& w, int body, bool momentum) {
  if (body < 0 || body >= w.body_count()) return {};
  const Body& B = w.body(body);
  Flight f{body, {}};
  for (int k = 0; k < B.count; ++k) {
    const int p = B.first + k;
    const ConstraintId id = momentum ? w.add(Homing{.p = p, .goal = w.x(p), .head = {.enabled = false}})
                                     : w.add(Telekinesis{.p = p, .goal = w.x(p), .head = {.enabled = false}});
    if (k == 0) f.first = id;
  }
  return f;
}

namespace {
ConstraintId part_of(const Flight& f, int k) { return {f.first.kind, f.first.index + k}; }
}  // namespace

void fly_body(World& w, const Flight& f, Pose goal, double duration_s) {
  if (f.body < 0 || !w.valid(f.first)) return;
  if (f.first.kind == kind_of<Telekinesis>()) {
    for (int k = 0; k < w.body(f.body).count; ++k) w.fly(part_of(f, k), w.posed(f.body, k, goal), duration_s);
    return;
  }
  if (!finite(goal.position) || !finite(goal.angle) || !std::isfinite(duration_s)) return;
  const std::int64_t k0 = w.substeps_done();
  const double n = std::round(std::max(duration_s, 0.0) * w.config().step_hz * w.config().substeps);
  for (int k = 0; k < w.body(f.body).count; ++k) {
    Homing& h = w.get<Homing>(part_of(f, k));
    h.goal = w.posed(f.body, k, goal);
    h.k0 = k0;
    h.k1 = k0 + static_cast<std::int64_t>(std::min(n, 1e15));
    w.enable(part_of(f, k), true);
  }
}

void land(World& w, const Flight& f) {
  if (f.body < 0 || !w.valid(f.first)) return;
  for (int k = 0; k < w.body(f.body).count; ++k) w.enable(part_of(f, k), false);
}

bool flying(const World& w, const Flight& f) {
  return f.body >= 0 && w.valid(f.first) && w.enabled(f.first);
}

bool arrived(const World& w, const Flight& f) {
  if (!flying(w, f)) return false;
  const std::int64_t k1 = f.first.kind == kind_of<Homing>() ? w.get<Homing>(f.first).k1 : w.get<Telekinesis>(f.first).k1;
  return w.substeps_done() >= k1;
}

ShotVerdict judge_shot(glm::vec2 from, glm::vec2 velocity, glm::vec2 dock, float damping_per_s,
                       const AimCone& cone) {
  ShotVerdict v;
  if (!finite(from) || !finite(velocity) || !finite(dock)) return v;
  const float speed = glm::length(velocity);
  const glm::vec2 to = dock - from;
  const float dist = glm::length(to);
  v.glide_px = damping_per_s > 0 ? speed / damping_per_s : 1e9f;
  v.rest_point = speed > 0 ? from + velocity * (std::min(v.glide_px, 1e6f) / speed) : from;
  if (speed <= 0 || dist <= 0) {
    v.aim_error = 0;
    v.capture = dist <= 0;
    v.arrive_s = 0.2;
    return v;
  }
  v.aim_error = std::fabs(wrapped_difference(direction_angle(velocity), direction_angle(to)));
  v.capture = speed >= cone.min_speed && v.aim_error <= cone.half_angle &&
              v.glide_px >= cone.reach * dist;
  v.arrive_s = std::clamp(1.2 * dist / speed, 0.15, 0.8);
  return v;
}

}  // namespace fandeck
