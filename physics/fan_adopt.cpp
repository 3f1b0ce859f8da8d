// Fan: a reload that keeps the fan. The new fan (new catalogue, new
// params) takes over the running one's state by label: the cover where it
// is, every blade the new catalogue still has at its pose (its sub-blades by
// their labels), the open state, blooms, the lock and the grid. New blades
// fly in from the cover to their place in the order; removed ones fly off
// the screen and are gone. A new ring or blade size is flown to and grown
// into over relayout_s (telekinesis and morphing rods), never jumped to.
#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan_carry.h"

namespace fandeck {

namespace {

float rad(float deg) { return deg * kPi / 180; }

FanParams under_magic(FanParams p) {  // the state is carried under magic; the scene follows
  p.magic = true;
  return p;
}

// What a relayout changes: where the fan hinges and how long its blades are.
// (Widths are only drawn: they change at once.)
bool same_geometry(const FanParams& a, const FanParams& b) {
  return a.ring == b.ring && a.blade_length == b.blade_length && a.sub_length == b.sub_length &&
         a.sub_hinge == b.sub_hinge;
}

// The rod that keeps body b's length (add_blade_body's Distance).
ConstraintId rod_of(const World& w, int b) {
  const int p = w.body(b).first;
  for (ConstraintId id{kind_of<Distance>(), 0}; w.valid(id); ++id.index) {
    const Distance& d = w.get<Distance>(id);
    if (d.a == p && d.b == p + 1) return id;
  }
  return {};
}

int first_unused(const std::vector<bool>& used, auto&& same) {
  for (std::size_t j = 0; j < used.size(); ++j)
    if (!used[j] && same(static_cast<int>(j))) return static_cast<int>(j);
  return -1;
}

}  // namespace

Fan::Fan(const Fan& from, Catalogue catalogue, FanParams params) : Fan(std::move(catalogue), under_magic(params)) {
  Carry::adopt(*this, from);
  if (!params.magic) set_magic(false, 0);  // ends the grid (blades fly home) and the lock
  params_.magic = params.magic;
}

void Fan::release_all(std::int64_t t_us) {
  advance_to(t_us);
  for (Finger& f : fingers_)
    if (f.id >= 0) let_go(f, {0, 0});
}

void Fan::Carry::place(Fan& f, int p, const Fan& old, int q) {
  for (int k = 0; k < 2; ++k) f.world_.teleport(p + k, old.world_.x(q + k));
}

// Blade i takes over old's blade j: its pose, bloom, seat, lock and grid angles.
void Fan::Carry::keep_blade(Fan& f, int i, const Fan& old, int j) {
  Blade& b = f.blades_[i];
  const Blade& o = old.blades_[j];
  place(f, b.pivot, old, o.pivot);
  const auto& subs = f.cat_.categories[i].subs;
  const auto& old_subs = old.cat_.categories[j].subs;
  std::vector<bool> used(old_subs.size(), false);
  const glm::vec2 tip_dir = unit_at(f.angle({Part::Kind::blade, i}));
  for (std::size_t s = 0; s < subs.size(); ++s) {
    const int q = f.world_.body(b.sub_body[s]).first;
    const int k = first_unused(used, [&](int m) { return old_subs[m].label == subs[s].label; });
    if (k >= 0) {
      used[k] = true;
      place(f, q, old, old.world_.body(o.sub_body[k]).first);
    } else {  // a new sub-blade: folded along its blade
      const glm::vec2 hinge = f.world_.x(b.pivot) + f.sub_hinge() * glm::length(f.world_.x(b.tip) - f.world_.x(b.pivot)) * tip_dir;
      f.world_.teleport(q, hinge);
      f.world_.teleport(q + 1, hinge + f.params_.sub_length * tip_dir);
    }
  }
  f.world_.set_scalar(b.bloom, old.world_.scalar(o.bloom));
  f.world_.get<ScalarGoal>(b.bloom_goal).goal = old.world_.get<ScalarGoal>(o.bloom_goal).goal;
  f.capture_family(i, false);  // its sub-blades' places, as they were
  if (!old.seated(j)) f.seat(i, false);
  b.strayed = o.strayed;
  b.grid_rel = o.grid_rel;
  f.aim(b.lock, old.world_.get<AngleRange>(o.lock).lo);
}

// A new blade starts under the cover, folded, off the ring until it lands.
void Fan::Carry::fold_at_cover(Fan& f, int i) {
  Blade& b = f.blades_[i];
  const float a = f.angle({Part::Kind::cover});
  const glm::vec2 ring = f.world_.x(f.ring_), d = unit_at(a);
  f.world_.teleport(b.pivot, ring);
  f.world_.teleport(b.tip, ring + f.params_.blade_length * d);
  for (int sb : b.sub_body) {
    const int q = f.world_.body(sb).first;
    f.world_.teleport(q, ring + f.sub_hinge() * f.params_.blade_length * d);
    f.world_.teleport(q + 1, f.world_.x(q) + f.params_.sub_length * d);
  }
  f.seat(i, false);
}

// Where each new blade goes: a run of new blades shares the gap between
// the seated blades either side evenly; after the last, open_deg apart (as
// a blade docked after the last, fan.cpp's slot_angle).
std::vector<float> Fan::Carry::slots(const Fan& f, const std::vector<bool>& fresh) {
  const int n = f.blade_count();
  std::vector<float> at(static_cast<std::size_t>(n), 0);
  float before = f.angle({Part::Kind::cover});
  for (int i = 0; i < n;) {
    if (!fresh[i]) {
      if (f.seated(i)) before = f.angle({Part::Kind::blade, i});
      ++i;
      continue;
    }
    int end = i, next = i;
    while (end < n && fresh[end]) ++end;
    for (next = end; next < n && !f.seated(next);) ++next;
    const float m = static_cast<float>(end - i);
    for (int k = i; k < end; ++k) {
      const float u = static_cast<float>(k - i + 1);
      at[k] = next < n ? before + u / (m + 1) * wrapped_difference(f.angle({Part::Kind::blade, next}), before)
                       : before + u * rad(f.params_.open_deg) * std::max(f.open(), 0.3f);
    }
    i = end;
  }
  return at;
}

// fan.cpp's dock, to a ring given (a relayout's, where the ring will be).
void Fan::Carry::lay_in(Fan& f, int i, glm::vec2 ring, float angle, float seconds) {
  Blade& b = f.blades_[i];
  b.docking = true;
  fly_body(f.world_, b.flight, {ring, angle}, seconds);
  const glm::vec2 hinge = ring + f.sub_hinge() * f.params_.blade_length * unit_at(angle);
  for (const Flight& s : b.sub_flight) fly_body(f.world_, s, {hinge, angle}, seconds);
}

// Old's blade j is gone from the catalogue (or was already leaving old):
// a copy of it and its sub-blades flies straight out along it, past the
// screen's far corner.
void Fan::Carry::leave(Fan& f, const Fan& old, const std::vector<int>& bodies, BladeSnapshot look) {
  Leaving l;
  l.look = std::move(look);
  l.look.attached = false;
  auto ends = [&](int body) {
    const int q = old.world_.body(body).first;
    return std::pair{old.world_.x(q), old.world_.x(q + 1)};
  };
  const auto [p0, t0] = ends(bodies.front());
  const glm::vec2 away = (glm::length(f.size_) + 2 * glm::length(t0 - p0)) * glm::normalize(t0 - p0);
  for (int body : bodies) {
    const auto [p, t] = ends(body);
    const int b = f.add_blade_body(p, direction_angle(t - p), glm::length(t - p), 1);
    l.bodies.push_back(b);
    l.flights.push_back(add_flight(f.world_, b));
    fly_body(f.world_, l.flights.back(), {p + away, direction_angle(t - p)}, leave_s);
  }
  f.leaving_.push_back(std::move(l));
}

// A new ring or blade size: every rod starts at the length it has on
// screen and grows to its new one while the cover flies to the new ring
// (its blades follow on their hinges); the table's friction lets go of the
// cover until it lands. Returns where the ring will be.
glm::vec2 Fan::Carry::relayout(Fan& f, const Fan& old) {
  World& w = f.world_;
  // As far from the new home as it was from the old one (a fan pulled aside
  // stays aside), at the cover's angle: the anchors' goals, which are where
  // old was flying the cover if it still is (the flight turns it a little
  // on the way: the blades pull on it).
  const glm::vec2 a0 = std::as_const(w).get<PointGoal>(f.anchor_[0]).goal;
  const glm::vec2 a1 = std::as_const(w).get<PointGoal>(f.anchor_[1]).goal;
  const glm::vec2 ring = a0 + f.params_.ring - old.params_.ring;
  std::vector<int> bodies{f.cover_body_};
  for (const Blade& b : f.blades_) {
    bodies.push_back(b.body);
    bodies.insert(bodies.end(), b.sub_body.begin(), b.sub_body.end());
  }
  for (int body : bodies) {
    const ConstraintId id = rod_of(w, body);
    if (!w.valid(id)) continue;
    const float to = std::as_const(w).get<Distance>(id).rest;
    const int p = w.body(body).first;
    w.get<Distance>(id).rest = glm::length(w.x(p + 1) - w.x(p));
    w.morph(id, to, relayout_s);
  }
  f.relayout_ = add_flight(w, f.cover_body_);
  const Pose home{ring, direction_angle(a1 - a0)};
  fly_body(w, f.relayout_, home, relayout_s);
  for (int k = 0; k < 2; ++k) {  // where the cover will be (a reload before it lands flies on there)
    w.get<PointGoal>(f.anchor_[k]).goal = w.posed(f.cover_body_, k, home);
    w.enable(f.anchor_[k], false);
  }
  return ring;
}

void Fan::Carry::adopt(Fan& f, const Fan& old) {
  World& w = f.world_;
  f.size_ = old.size_;
  place(f, f.ring_, old, old.ring_);
  // The table's friction holds the cover where it is (no finger carries
  // over), or where old was flying it to.
  const bool flying_home = flying(old.world_, old.relayout_);
  for (int k = 0; k < 2; ++k)
    w.get<PointGoal>(f.anchor_[k]).goal = flying_home ? old.world_.get<PointGoal>(old.anchor_[k]).goal : w.x(f.ring_ + k);
  w.set_scalar(f.open_, old.open());
  w.get<ScalarGoal>(f.open_goal_).goal = old.world_.get<ScalarGoal>(old.open_goal_).goal;
  const int n = f.blade_count();
  std::vector<bool> used(static_cast<std::size_t>(old.blade_count()), false), fresh(static_cast<std::size_t>(n), false);
  std::vector<bool> redock(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const std::string& label = f.cat_.categories[i].label;
    const int j = first_unused(used, [&](int m) { return old.cat_.categories[m].label == label; });
    if (j < 0) {
      fresh[i] = true;
      fold_at_cover(f, i);
      continue;
    }
    used[j] = true;
    keep_blade(f, i, old, j);
    redock[i] = old.blades_[j].docking;
  }
  f.grid_ = old.grid_;
  f.locked_ = old.locked_;
  const glm::vec2 ring = same_geometry(f.params_, old.params_) && !flying_home ? w.x(f.ring_) : relayout(f, old);
  f.relink();
  const std::vector<float> at = slots(f, fresh);
  const float cover = f.angle({Part::Kind::cover});
  for (int i = 0; i < n; ++i) {
    if (fresh[i]) {
      f.blades_[i].grid_rel = wrapped_difference(at[i], cover);
      f.aim(f.blades_[i].lock, f.blades_[i].grid_rel);
      if (!f.grid_) lay_in(f, i, ring, at[i], flying(w, f.relayout_) ? relayout_s : lay_in_s);
    } else if (redock[i] && !f.grid_) {
      f.dock(i, f.params_.dock_s, f.slot_angle(i));
    }
  }
  const FanSnapshot was = old.snapshot();
  for (int j = 0; j < old.blade_count(); ++j) {
    if (used[j]) continue;
    std::vector<int> bodies{old.blades_[j].body};
    bodies.insert(bodies.end(), old.blades_[j].sub_body.begin(), old.blades_[j].sub_body.end());
    leave(f, old, bodies, was.blades[static_cast<std::size_t>(j)]);
  }
  for (std::size_t k = 0; k < old.leaving_.size(); ++k) leave(f, old, old.leaving_[k].bodies, was.leaving[k]);
  f.relink();
  f.arm_breaks();
  f.capture_group(false);
  f.place_cells();
}

void Fan::Carry::step(Fan& f) {
  World& w = f.world_;
  std::erase_if(f.leaving_, [&](const Leaving& l) {
    if (!arrived(w, l.flights.front())) return false;
    for (std::size_t k = 0; k < l.bodies.size(); ++k) {  // gone: held still off screen, never drawn
      land(w, l.flights[k]);
      const int p = w.body(l.bodies[k]).first;
      for (int q = p; q < p + 2; ++q) w.set_inverse_mass(q, 0);
    }
    return true;
  });
  if (arrived(w, f.relayout_)) {
    land(w, f.relayout_);
    for (int k = 0; k < 2; ++k) {
      w.get<PointGoal>(f.anchor_[k]).goal = w.x(f.ring_ + k);
      w.enable(f.anchor_[k], true);
    }
  }
}

void Fan::Carry::snapshot(const Fan& f, FanSnapshot& s) {
  for (const Leaving& l : f.leaving_) {
    BladeSnapshot o = l.look;
    auto at = [&](BladeSnapshot& b, int body) {
      const int p = f.world_.body(body).first;
      b.pivot = f.world_.x(p), b.tip = f.world_.x(p + 1);
      b.angle_deg = direction_angle(b.tip - b.pivot) * 180 / kPi;
    };
    at(o, l.bodies[0]);
    for (std::size_t k = 0; k < o.children.size() && k + 1 < l.bodies.size(); ++k) at(o.children[k], l.bodies[k + 1]);
    s.leaving.push_back(std::move(o));
  }
}

}  // namespace fandeck
