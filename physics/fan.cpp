#include "physics/fan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "physics/angle.h"

namespace fandeck {

namespace {
float rad(float deg) { return deg * kPi / 180; }

// A design-time slider in [0, 1]: 1 is rigid; lower is softer and bouncier
// (frequency and damping ratio both fall).
Stiffness slider(float s) {
  if (!(s < 0.999f)) return Stiffness::rigid();
  s = std::max(s, 0.0f);
  return Stiffness::spring(0.5f + 24 * s * s, 0.2f + 0.8f * s);
}
}  // namespace

int Fan::add_blade_body(glm::vec2 pivot, float angle, float length, float inverse_mass) {
  const glm::vec2 xs[2] = {pivot, pivot + length * unit_at(angle)};
  const float ws[2] = {inverse_mass, inverse_mass};
  const int b = world_.add_body(xs, ws);
  const int p = world_.body(b).first;
  world_.add(Distance{.a = p, .b = p + 1, .rest = length});
  return b;
}

Fan::Fan(Catalogue catalogue, FanParams params)
    : cat_(std::move(catalogue)), params_(params), world_([&] {
        WorldConfig c = params.world;
        c.damping_per_s = params.damping_per_s;
        return c;
      }()) {
  const FanParams& P = params_;
  const float c0 = rad(P.cover_deg);
  cover_body_ = add_blade_body(P.ring, c0, P.blade_length, P.cover_inverse_mass);
  ring_ = world_.body(cover_body_).first;
  cover_tip_ = ring_ + 1;
  world_.set_inverse_mass(ring_, P.ring_inverse_mass);
  open_ = world_.add_scalar(1, 1, 0, 1);
  blades_.resize(cat_.categories.size());
  for (std::size_t i = 0; i < blades_.size(); ++i) {
    Blade& b = blades_[i];
    const float a = c0 + rad(P.open_deg) * (i + 1);
    b.body = add_blade_body(P.ring, a, P.blade_length, P.blade_inverse_mass);
    b.pivot = world_.body(b.body).first;
    b.tip = b.pivot + 1;
    b.bloom = world_.add_scalar(0, 1, 0, 1);
    const glm::vec2 hinge = P.ring + P.sub_hinge * P.blade_length * unit_at(a);
    for (std::size_t j = 0; j < cat_.categories[i].subs.size(); ++j)
      b.sub_body.push_back(add_blade_body(hinge, a, P.sub_length, P.sub_inverse_mass));
  }
  // Hinges: blades on the ring, sub-blades on their blade.
  for (Blade& b : blades_) {
    b.hinge = world_.add(Pivot{.p = b.pivot, .a = ring_, .b = ring_});
    for (int s : b.sub_body)
      world_.add(Pivot{.p = world_.body(s).first, .a = b.pivot, .b = b.tip, .t = P.sub_hinge});
  }
  // Table friction: the idle cover stays where it was put (solved before the
  // ordering, so a blade dragged round can still carry the fan with it).
  for (int k = 0; k < 2; ++k)
    anchor_[k] = world_.add(PointGoal{.p = ring_ + k, .goal = world_.x(ring_ + k)}, Stiffness::settle(0.05f));
  // Open state and blooms: custom scalars that drift to their goals.
  const Stiffness drift = Stiffness::settle(P.drift_s);
  open_goal_ = world_.add(ScalarGoal{.s = open_, .goal = 1}, drift);
  for (Blade& b : blades_) b.bloom_goal = world_.add(ScalarGoal{.s = b.bloom, .goal = 0}, drift);
  // The ordering force field between neighbours, and spread springs holding
  // each blade at its slot from the cover (sub-blade: from its blade), both
  // scaled by the open state (bloom). Category blades are linked by relink().
  const Stiffness spread = Stiffness::spring(P.spread_hz, P.spread_zeta);
  auto order = [&](int p, int q, int r0, int r1, int s, float mn, float mx) {
    return world_.add(AngleRange{.p = p, .q = q, .r0 = r0, .r1 = r1, .lo = 0, .hi = rad(P.closed_deg),
                                 .scalar = s, .lo_per_scalar = rad(mn), .hi_per_scalar = rad(mx - P.closed_deg),
                                 .shock = true, .hinged = true});
  };
  auto spring = [&](int p, int q, int r0, int r1, int s, float deg) {
    return world_.add(AngleRange{.p = p, .q = q, .r0 = r0, .r1 = r1, .scalar = s, .lo_per_scalar = rad(deg),
                                 .hi_per_scalar = rad(deg), .hinged = true}, spread);
  };
  for (Blade& b : blades_) {  // springs first: the fingers override them
    b.spread = spring(b.pivot, b.tip, ring_, cover_tip_, open_, P.open_deg);
    for (std::size_t j = 0; j < b.sub_body.size(); ++j) {
      const int q = world_.body(b.sub_body[j]).first;
      spring(q, q + 1, b.pivot, b.tip, b.bloom, P.sub_open_deg * (j + 1));
    }
  }
  // The fingers: super strength over all but the ordering, which has the last
  // word so no finger can push a blade through another.
  for (Finger& f : fingers_) f.grip = add_grip(world_, P.magic ? grip_strength() : Stiffness::spring(6, 0.7f));
  for (Blade& b : blades_) {
    b.order = order(b.pivot, b.tip, ring_, cover_tip_, open_, P.min_deg, P.max_deg);
    int r0 = b.pivot;
    for (int sb : b.sub_body) {
      const int q = world_.body(sb).first;
      order(q, q + 1, r0, r0 + 1, b.bloom, P.sub_min_deg, P.sub_max_deg);
      r0 = q;
    }
  }
  // The last blade never comes round to the cover from behind.
  const int open_enough = world_.add_condition([s = open_](const World& w) { return w.scalar(s) >= 0.5f; });
  wrap_ = world_.add(AngleRange{.p = ring_, .q = cover_tip_, .r0 = ring_, .r1 = cover_tip_,
                                .lo = rad(P.min_deg), .hi = kTwoPi - rad(P.min_deg)}, Stiffness::rigid(), open_enough);
  // Magic: lock, re-orient, grid holds, flights.
  const int lock = world_.add_condition([this](const World&) { return locked(); });
  for (Blade& b : blades_)
    b.lock = world_.add(AngleRange{.p = b.pivot, .q = b.tip, .r0 = ring_, .r1 = cover_tip_, .hinged = true},
                        slider(P.lock_strength), lock);
  // Re-orient: each body its own absolute spring, so the fan turns as a unit
  // with exactly the slider's motion whatever it carries.
  const ConstraintHead off{.enabled = false};
  reorient_spring_ = world_.add(AngleRange{.p = ring_, .q = cover_tip_, .head = off}, slider(P.reorient_strength));
  for (Blade& b : blades_)
    b.turn = world_.add(AngleRange{.p = b.pivot, .q = b.tip, .hinged = true, .head = off}, slider(P.reorient_strength));
  for (Blade& b : blades_) {
    b.hold_pivot = world_.add(PointGoal{.p = b.pivot, .head = off}, slider(P.grid_strength));
    b.hold_tip = world_.add(PointGoal{.p = b.tip, .head = off}, slider(P.grid_strength));
    b.flight = add_flight(world_, b.body);
    for (int sb : b.sub_body) b.sub_flight.push_back(add_flight(world_, sb));
  }
  relink();
}

// Ordering and spread link each attached blade to the previous attached one
// (the cover for the first); while a finger holds the cover, its pair also
// pushes the open state, so turning the cover opens or closes the fan.
void Fan::relink() {
  int p = ring_, q = cover_tip_, rank = 0;
  const bool pushing = cover_fingers() > 0;
  for (Blade& b : blades_) {
    AngleRange& o = world_.get<AngleRange>(b.order);
    o.r0 = p, o.r1 = q, o.push_scalar = pushing && p == ring_;
    AngleRange& s = world_.get<AngleRange>(b.spread);
    s.lo_per_scalar = s.hi_per_scalar = rad(params_.open_deg) * static_cast<float>(rank + 1);
    s.push_scalar = o.push_scalar;
    for (ConstraintId id : {b.order, b.spread}) world_.enable(id, b.attached);
    if (b.attached) p = b.pivot, q = b.tip, ++rank;
  }
  AngleRange& w = world_.get<AngleRange>(wrap_);
  w.r0 = p, w.r1 = q;
  world_.enable(wrap_, p != ring_);
}

std::array<int, 2> Fan::particles(Part part) const {
  const int n = blade_count();
  if (part.kind == Part::Kind::cover) return {ring_, cover_tip_};
  if (part.blade < 0 || part.blade >= n) return {-1, -1};
  const Blade& b = blades_[part.blade];
  if (part.kind == Part::Kind::blade) return {b.pivot, b.tip};
  if (part.kind != Part::Kind::sub_blade || part.sub < 0 || part.sub >= static_cast<int>(b.sub_body.size()))
    return {-1, -1};
  const int q = world_.body(b.sub_body[part.sub]).first;
  return {q, q + 1};
}

float Fan::angle(Part part) const {
  const auto [p, q] = particles(part);
  return p < 0 ? 0.0f : direction_angle(world_.x(q) - world_.x(p));
}

// The part under a point: of all parts whose strip (centre line +- half the
// width, not past either end) holds it, the one whose centre line is nearest.
Part Fan::hit_test(glm::vec2 at) const {
  Part best;
  float best_d = 1e30f;
  auto consider = [&](Part part, float width) {
    const auto [p, q] = particles(part);
    float t;
    const float d = segment_distance(at, world_.x(p), world_.x(q), &t);
    if (t > 0 && t < 1 && d <= 0.5f * width && d < best_d) best = part, best_d = d;
  };
  if (!finite(at)) return best;
  consider({Part::Kind::cover}, params_.blade_width);
  for (int i = 0; i < blade_count(); ++i) {
    consider({Part::Kind::blade, i}, params_.blade_width);
    if (world_.scalar(blades_[i].bloom) >= 0.5f)
      for (int j = 0; j < static_cast<int>(blades_[i].sub_body.size()); ++j)
        consider({Part::Kind::sub_blade, i, j}, params_.sub_width);
  }
  return best;
}

Fan::Finger* Fan::finger(int id) {
  auto f = std::find_if(fingers_.begin(), fingers_.end(), [id](const Finger& f) { return f.id == id; });
  return id >= 0 && f != fingers_.end() ? &*f : nullptr;
}

int Fan::cover_fingers() const {
  auto on_cover = [](const Finger& f) { return f.id >= 0 && f.part.kind == Part::Kind::cover; };
  return static_cast<int>(std::count_if(fingers_.begin(), fingers_.end(), on_cover));
}

bool Fan::finger_begin(int id, Part part, glm::vec2 p, std::int64_t t_us) {
  advance_to(t_us);
  const auto [a, b] = particles(part);
  if (id < 0 || a < 0 || finger(id) || !finite(p)) return false;
  auto free = std::find_if(fingers_.begin(), fingers_.end(), [](const Finger& f) { return f.id < 0; });
  const bool hinged = part.kind == Part::Kind::sub_blade ||
                      (part.kind == Part::Kind::blade && blades_[part.blade].attached);
  if (free == fingers_.end() || !grip(world_, free->grip, a, b, p, p, hinged)) return false;
  free->id = id, free->part = part;
  // Super strength: a gripped blade swings about its hinge with a heavy tip,
  // so the ordering pushes its neighbours out of the way, not it.
  if (hinged) world_.set_inverse_mass(b, 0.02f * world_.inverse_mass(b));
  reorient(-1, t_us);  // the user takes over
  if (part.kind == Part::Kind::blade && flying(world_, blades_[part.blade].flight) && !grid_) {
    land_all(blades_[part.blade]);  // caught in flight: the finger has it now
    blades_[part.blade].docking = false;
  }
  if (part.kind == Part::Kind::cover) {
    set_anchor(false);
    world_.enable(open_goal_, false);  // the finger decides the open state now
    if (cover_fingers() == 2 && params_.magic && !locked_) capture_lock();
    relink();
  }
  return true;
}

void Fan::set_anchor(bool on) {  // re-homed where the cover is now
  for (int k = 0; k < 2; ++k) world_.get<PointGoal>(anchor_[k]).goal = world_.x(ring_ + k), world_.enable(anchor_[k], on);
}

void Fan::finger_move(int id, glm::vec2 p, std::int64_t t_us) {
  advance_to(t_us);
  Finger* f = finger(id);
  if (!f || !finite(p)) return;
  move_grip(world_, f->grip, p);
  if (f->part.kind != Part::Kind::blade || !params_.magic || grid_ || cover_fingers() == 0) return;
  const Blade& b = blades_[f->part.blade];
  const float reach = world_.get<Grab>(f->grip).t * params_.blade_length;  // where it was gripped
  if (b.attached && glm::length(p - world_.x(ring_)) > reach + params_.detach_px) detach(f->part.blade, p);
}

void Fan::restore_mass(Part part) {
  const bool blade = part.kind == Part::Kind::blade;
  if (part.kind != Part::Kind::cover)
    world_.set_inverse_mass(particles(part)[1], blade ? params_.blade_inverse_mass : params_.sub_inverse_mass);
}

void Fan::detach(int i, glm::vec2 toward) {
  Blade& b = blades_[i];
  for (Finger& f : fingers_)  // now a free body: it moves whole under the finger
    if (f.id >= 0 && f.part == Part{Part::Kind::blade, i}) {
      restore_mass(f.part);
      world_.get<Grab>(f.grip).hinged = false;
    }
  b.attached = false;
  world_.enable(b.hinge, false);
  relink();
  const glm::vec2 d = toward - world_.x(ring_);  // the fan flinches toward the tear
  if (glm::length(d) > 0) world_.set_body_velocity(cover_body_, world_.velocity(ring_) + params_.jerk_px_s * glm::normalize(d));
}

void Fan::finger_end(int id, glm::vec2 p, glm::vec2 v, std::int64_t t_us) {
  advance_to(t_us);
  Finger* f = finger(id);
  if (!f) return;
  if (finite(p)) move_grip(world_, f->grip, p);
  const Part part = f->part;
  restore_mass(part);
  release_grip(world_, f->grip, finite(v) ? v : glm::vec2{0, 0});
  f->id = -1;
  if (part.kind == Part::Kind::cover && cover_fingers() == 0) {
    world_.get<ScalarGoal>(open_goal_).goal = open() >= 0.5f ? 1.0f : 0.0f;  // drift the rest of the way
    world_.enable(open_goal_, true);
    set_anchor(true);
    relink();
  }
  if (part.kind != Part::Kind::blade || blades_[part.blade].attached || grid_ || !params_.magic) return;
  const Blade& b = blades_[part.blade];
  const glm::vec2 hinge = world_.x(b.pivot), ring = world_.x(ring_);
  if (segment_distance(ring, hinge, world_.x(b.tip)) < params_.attach_px)  // brought back near the ring
    return dock(part.blade, params_.dock_s, slot_angle(part.blade));
  const ShotVerdict shot = judge_shot(hinge, finite(v) ? v : glm::vec2{0, 0}, ring, params_.damping_per_s, params_.aim);
  if (shot.capture) dock(part.blade, static_cast<float>(shot.arrive_s), slot_angle(part.blade));
}

// The slot between the attached neighbours (after the last one at the end).
float Fan::slot_angle(int i) const {
  float before = angle({Part::Kind::cover});
  for (int k = i - 1; k >= 0; --k)
    if (blades_[k].attached) {
      before = angle({Part::Kind::blade, k});
      break;
    }
  for (int k = i + 1; k < blade_count(); ++k)
    if (blades_[k].attached) return before + 0.5f * wrapped_difference(angle({Part::Kind::blade, k}), before);
  return before + rad(params_.open_deg) * std::max(open(), 0.3f);
}

void Fan::fly(int i, Pose pose, float seconds) {
  Blade& b = blades_[i];
  fly_body(world_, b.flight, pose, seconds);
  const glm::vec2 hinge = pose.position + params_.sub_hinge * params_.blade_length * unit_at(pose.angle);
  for (const Flight& f : b.sub_flight) fly_body(world_, f, {hinge, pose.angle}, seconds);  // folded along
}

void Fan::dock(int i, float seconds, float angle) {
  blades_[i].docking = true;
  fly(i, {world_.x(ring_), angle}, seconds);
}

Pose Fan::cell(int i) const {
  const float w = params_.blade_width + params_.grid_gap, g = params_.grid_gap;
  const int cols = std::max(1, static_cast<int>((size_.x - g) / w));
  const int col = i % cols, row = i / cols;
  return {{g + 0.5f * params_.blade_width + col * w, g + params_.blade_length + row * (params_.blade_length + g)},
          -0.5f * kPi};
}

void Fan::on_step() {
  for (Blade& b : blades_) {
    if (!arrived(world_, b.flight)) continue;
    land_all(b);
    if (b.docking) {
      b.docking = false, b.attached = true;
      world_.enable(b.hinge, true);
      relink();
    } else if (grid_) {  // hold the cell with the grid stiffness
      const Pose c = cell(static_cast<int>(&b - blades_.data()));
      world_.get<PointGoal>(b.hold_pivot).goal = world_.posed(b.body, 0, c);
      world_.get<PointGoal>(b.hold_tip).goal = world_.posed(b.body, 1, c);
      hold(b, true);
    }
  }
}

void Fan::hold(Blade& b, bool on) {
  world_.enable(b.hold_pivot, on);
  world_.enable(b.hold_tip, on);
}

void Fan::land_all(Blade& b) {
  land(world_, b.flight);
  for (const Flight& f : b.sub_flight) land(world_, f);
}

void Fan::aim(ConstraintId id, float angle, bool on) {  // an angle spring's goal
  AngleRange& r = world_.get<AngleRange>(id);
  r.lo = r.hi = angle;
  world_.enable(id, on);
}

void Fan::capture_lock() {
  const float cover = angle({Part::Kind::cover});
  for (int i = 0; i < blade_count(); ++i)
    aim(blades_[i].lock, wrapped_difference(angle({Part::Kind::blade, i}), cover), true);
}

bool Fan::set_lock(bool on, std::int64_t t_us) {
  advance_to(t_us);
  if (!params_.magic) return false;
  if (on && !locked()) capture_lock();
  locked_ = on;
  return true;
}

// The cover turns (the blades locked to it) until the blade stands upright.
bool Fan::reorient(int i, std::int64_t t_us) {
  advance_to(t_us);
  if (i < 0) {
    if (reorient_ >= 0) set_anchor(cover_fingers() == 0);
    reorient_ = -1;
    world_.enable(reorient_spring_, false);
    for (Blade& b : blades_) world_.enable(b.turn, false);
    return true;
  }
  if (!params_.magic || grid_ || i >= blade_count() || !blades_[i].attached) return false;
  const float cover = angle({Part::Kind::cover});
  const float goal = -0.5f * kPi - wrapped_difference(angle({Part::Kind::blade, i}), cover);
  aim(reorient_spring_, goal, true);
  for (int k = 0; k < blade_count(); ++k)
    aim(blades_[k].turn, goal + wrapped_difference(angle({Part::Kind::blade, k}), cover), blades_[k].attached);
  set_anchor(false);
  reorient_ = i;
  return true;
}

bool Fan::set_grid(bool on, std::int64_t t_us) {
  advance_to(t_us);
  if (!params_.magic) return false;
  if (on == grid_) return true;
  reorient(-1, t_us);
  grid_ = on;
  for (int i = 0; i < blade_count(); ++i) {
    Blade& b = blades_[i];
    hold(b, false);
    if (on) {
      b.attached = b.docking = false;
      world_.enable(b.hinge, false);
      world_.get<ScalarGoal>(b.bloom_goal).goal = 0;
      fly(i, cell(i), params_.grid_s);
    } else {  // back to the fan, at its open spacing
      dock(i, params_.grid_s, angle({Part::Kind::cover}) + rad(params_.open_deg) * (i + 1) * open());
    }
  }
  relink();
  return true;
}

void Fan::resize(float width, float height, std::int64_t t_us) {
  advance_to(t_us);
  if (!(width > 0 && height > 0 && std::isfinite(width) && std::isfinite(height))) return;
  size_ = {width, height};
  if (!grid_) return;
  for (int i = 0; i < blade_count(); ++i) hold(blades_[i], false), fly(i, cell(i), params_.grid_s);  // re-flow
}

void Fan::tap(Part part, std::int64_t t_us) {  // toggle a drift goal: open state or bloom
  advance_to(t_us);
  if (particles(part)[0] < 0) return;
  // Opening or closing moves every blade off the slot a re-orient's springs
  // hold it at; left on, they fight the ordering and, with the cover's
  // anchor off, drive the whole fan away. The re-orient ends here.
  if (part.kind == Part::Kind::cover) reorient(-1, t_us);
  const ConstraintId id = part.kind == Part::Kind::cover ? open_goal_ : blades_[part.blade].bloom_goal;
  ScalarGoal& g = world_.get<ScalarGoal>(id);
  g.goal = g.goal > 0.5f ? 0.0f : 1.0f;
  world_.enable(id, true);
}

void Fan::advance_to(std::int64_t t_us) {
  world_.advance_to_us(t_us, [this] { on_step(); });
}

bool Fan::at_rest() const {
  auto busy = [this](const Blade& b) { return b.docking || world_.get<Telekinesis>(b.flight.first).head.enabled; };
  const bool touched = std::any_of(fingers_.begin(), fingers_.end(), [](const Finger& f) { return f.id >= 0; });
  return !touched && std::none_of(blades_.begin(), blades_.end(), busy) && world_.at_rest();
}

FanSnapshot Fan::snapshot() const {
  FanSnapshot s{world_.time() * 1000, open(), locked(), grid_, {}, {}};
  auto fill = [&](BladeSnapshot& o, int id, const std::string& label, Rgb rgb, Part part, float width) {
    const auto [p, q] = particles(part);
    o.id = id, o.label = label, o.rgb = rgb, o.width_px = width;
    o.pivot = world_.x(p), o.tip = world_.x(q);
    o.angle_deg = angle(part) * 180 / kPi;
  };
  fill(s.cover, -1, cat_.title, {250, 248, 240}, {Part::Kind::cover}, params_.blade_width);
  const int n = blade_count();
  for (int i = 0; i < n; ++i) {
    const Category& c = cat_.categories[i];
    BladeSnapshot& o = s.blades.emplace_back();
    fill(o, i, c.label, c.rgb, {Part::Kind::blade, i}, params_.blade_width);
    o.attached = blades_[i].attached;
    o.expanded = expanded(i);
    for (int j = 0; j < static_cast<int>(c.subs.size()); ++j)
      fill(o.children.emplace_back(), n + i * static_cast<int>(c.subs.size()) + j, c.subs[j].label,
           c.subs[j].rgb, {Part::Kind::sub_blade, i, j}, params_.sub_width);
  }
  return s;
}

}  // namespace fandeck
