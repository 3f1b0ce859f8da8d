// Fan: the constraint table (declare), then the intents. Geometry (slots,
// cells, hit test, draw order, snapshot) is in fan_layout.cpp; the
// conditions and the links between neighbours in fan_rules.cpp.
#include "physics/fan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan_carry.h"

namespace fandeck {

namespace {
float rad(float deg) { return deg * kPi / 180; }

// A design-time slider in [0, 1]: 1 is rigid; lower is softer and bouncier
// (frequency and damping ratio both fall).
Stiffness slider(float s) {
  if (!(s < 0.999f)) return Stiffness::rigid();
  s = std::max(s, 0.0f);
  return Stiffness::spring(0.5f + 24 * s * s, std::min(1.0f, 0.2f + 0.9f * s));
}

// The grid slider keeps the flight's pace (most of the way in `seconds`) and
// shapes it: weak overshoots the cell and swings back, strong comes straight in.
Stiffness grid_pull(float s, float seconds) {
  const Stiffness pace = Stiffness::settle(std::max(seconds, 0.05f), 0.99f);
  return Stiffness::spring(pace.hz, 0.15f + 0.85f * std::clamp(s, 0.0f, 1.0f));
}

// A spring whose step response first meets its goal after `seconds` (and,
// with zeta < 1, would then overshoot it: at a bound it stops there), with
// the air's damping (which slows scalars too) counted in zeta.
Stiffness arrive(float seconds, float zeta, float air_per_s) {
  zeta = std::clamp(zeta, 0.05f, 0.95f);
  const float omega = (kPi - std::acos(zeta)) / (std::sqrt(1 - zeta * zeta) * std::max(seconds, 0.01f));
  return Stiffness::spring(omega / (2 * kPi), std::max(zeta - 0.5f * air_per_s / omega, 0.0f));
}

// An angle range from r0->r1 to p->q (both on hinges), optionally scaled by a scalar.
AngleRange range(int p, int q, float lo, float hi, int s = -1, float lo_s = 0, float hi_s = 0) {
  return {.p = p, .q = q, .r0 = -1, .r1 = -1, .lo = lo, .hi = hi, .scalar = s, .lo_per_scalar = lo_s,
          .hi_per_scalar = hi_s, .hinged = true};
}
AngleRange ordering(AngleRange r) {
  r.shock = true;
  return r;
}
}  // namespace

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
  open_ = world_.add_scalar(1, 1, 0, 1);
  blades_.resize(cat_.categories.size());
  for (std::size_t i = 0; i < blades_.size(); ++i) {
    Blade& b = blades_[i];
    const float a = c0 + rad(P.open_deg) * static_cast<float>(i + 1);
    b.body = add_blade_body(P.ring, a, P.blade_length, P.blade_inverse_mass);
    b.pivot = world_.body(b.body).first;
    b.tip = b.pivot + 1;
    b.bloom = world_.add_scalar(0, 1, 0, 1);
    const glm::vec2 hinge = P.ring + sub_hinge() * P.blade_length * unit_at(a);
    for (std::size_t j = 0; j < cat_.categories[i].subs.size(); ++j)
      b.sub_body.push_back(add_blade_body(hinge, a, P.sub_length, P.sub_inverse_mass, &b.sub_rod.emplace_back()));
  }
  declare();
  place_cells();
  magic_ = P.magic;
  apply_magic();
}

// The paper's listing: every constraint of the fan, with its kind, its
// strength and its condition. Solved in this order each iteration; the
// fingers come after the springs (super strength) and before the ordering
// (which has the last word: no finger pushes a blade through another).
void Fan::declare() {
  const FanParams& P = params_;
  const int n = blade_count();
  // Hinges: blades on the ring (breaking by distance), sub-blades on their blade.
  for (Blade& b : blades_) b.hinge = world_.add(Hinge{.p = b.pivot, .a = ring_}, Stiffness::spring(P.hinge_hz));
  for (int i = 0; i < n; ++i) declare_subs(i);
  // Table friction: the idle cover stays where it was put; while the fan
  // re-orients, it turns about its rivet, which stays.
  for (int k = 0; k < 2; ++k)
    anchor_[k] = world_.add(PointGoal{.p = ring_ + k, .goal = world_.x(ring_ + k)}, Stiffness::settle(0.05f),
                            rule(k == 0 ? Rule::pinned : Rule::anchored));
  // OpenState.Relax[1, !cover.IsTouched] drifts toward its goal (the cover's
  // pairs below push it while the cover is touched); each bloom alike.
  const Stiffness drift = arrive(P.drift_s, P.drift_zeta, P.damping_per_s);
  open_goal_ = world_.add(ScalarGoal{.s = open_, .goal = 1}, drift, rule(Rule::anchored));
  for (Blade& b : blades_) b.bloom_goal = world_.add(ScalarGoal{.s = b.bloom, .goal = 0}, drift);
  for (int i = 0; i < n; ++i) declare_blade(i);
  for (Finger& f : fingers_) f.grip = add_grip(world_, grip_strength());
  // Ordering: never closer than the minimum gap; the maximum gap only while
  // the fan opens or closes (leafing drags no neighbour along).
  for (int i = 0; i < n; ++i) {
    Blade& b = blades_[i];
    b.gap_min = world_.add(ordering(range(b.pivot, b.tip, 0, kPi, open_, rad(P.min_deg))), Stiffness::rigid(),
                           rule(Rule::ordered, i));
  }
  for (int i = 0; i < n; ++i) {
    Blade& b = blades_[i];
    b.gap_max = world_.add(ordering(range(b.pivot, b.tip, -0.5f * kPi, rad(P.closed_deg), open_, 0,
                                          rad(P.max_deg - P.closed_deg))),
                           Stiffness::rigid(), rule(Rule::spacing, i));
  }
  for (int i = 0; i < n; ++i) {  // sub-blades: the same, by their bloom
    Blade& b = blades_[i];
    int r0 = b.pivot;
    float further = std::max(P.sub_first_deg - P.sub_open_deg, 0.0f);  // the first, from its blade
    for (std::size_t j = 0; j < b.sub_body.size(); ++j) {
      const int q = world_.body(b.sub_body[j]).first;
      // Where both gaps hold (most of the time: not bloomed, not in the
      // grid) one record keeps the pair between them, at one projection.
      const float widen = rad(P.sub_max_deg + further - P.closed_deg);
      AngleRange lo = ordering(range(q, q + 1, 0, kPi, b.bloom, rad(P.sub_min_deg)));
      AngleRange hi = ordering(range(q, q + 1, -0.5f * kPi, rad(P.closed_deg), b.bloom, 0, widen));
      AngleRange both = ordering(range(q, q + 1, 0, rad(P.closed_deg), b.bloom, rad(P.sub_min_deg), widen));
      lo.r0 = hi.r0 = both.r0 = r0, lo.r1 = hi.r1 = both.r1 = r0 + 1;
      b.sub_order.push_back(world_.add(lo, Stiffness::rigid(), rule(Rule::sub_min_gap, i, true)));
      b.sub_order.push_back(world_.add(hi, Stiffness::rigid(), rule(Rule::sub_max_gap, i, true)));
      b.sub_order.push_back(world_.add(both, Stiffness::rigid(), rule(Rule::sub_gaps, i, true)));
      r0 = q, further = 0;
    }
    lighten_family(i);
  }
  // No blade comes round to the cover from behind: from the cover, each keeps
  // room for the blades after it (relink sets how much).
  for (int i = 0; i < n; ++i) {
    AngleRange span = range(blades_[i].pivot, blades_[i].tip, 0, kTwoPi - rad(P.min_deg), open_);
    span.r0 = ring_, span.r1 = cover_tip_;
    blades_[i].span = world_.add(span, Stiffness::rigid(), rule(Rule::ordered, i));
  }
  // Re-orient: the cover (and each blade below) turns to its goal, as a unit.
  cover_turn_ = world_.add(AngleRange{.p = ring_, .q = cover_tip_}, slider(P.reorient_strength), rule(Rule::turning));
  const Stiffness lock = slider(P.lock_strength), turn = slider(P.reorient_strength);
  const Stiffness grid = grid_pull(P.grid_strength, P.grid_s), edge = Stiffness::spring(P.edge_hz, 0.7f);
  for (int i = 0; i < n; ++i) {
    Blade& b = blades_[i];
    AngleRange keep = range(b.pivot, b.tip, 0, 0);  // from the cover, as captured
    keep.r0 = ring_, keep.r1 = cover_tip_;
    b.lock = world_.add(keep, lock, rule(Rule::locked, i));
    b.turn = world_.add(range(b.pivot, b.tip, 0, 0), turn, rule(Rule::turning, i));
    for (int k = 0; k < 2; ++k) b.edge[k] = world_.add(Bounds{.p = b.pivot + k}, edge, rule(Rule::loose, i));
    declare_grid(i, grid);
    b.flight = add_flight(world_, b.body, true);
    for (int sb : b.sub_body) b.sub_flight.push_back(add_flight(world_, sb, true));
  }
  relink();
}

// A blade's springs: its even slot from the cover (while the fan opens or
// closes) and its grouping goal, the angle it was left at (open): the
// rivet's friction, so turning the cover alone still opens and closes the
// fan, and a fan pulled along keeps its blades' angles. Goals are set where
// the blades were left, in order: nothing for the ordering to fight. No goal
// measures from a neighbour: no chain of springs whose slow modes creep.
void Fan::declare_blade(int i) {
  const FanParams& P = params_;
  Blade& b = blades_[i];
  const Stiffness spread = Stiffness::spring(P.spread_hz, P.spread_zeta);
  AngleRange slot = range(b.pivot, b.tip, 0, 0, open_, 0, 0);
  slot.r0 = ring_, slot.r1 = cover_tip_;
  b.spread = world_.add(slot, spread, rule(Rule::spacing, i));
  b.group = world_.add(range(b.pivot, b.tip, 0, 0), spread, rule(Rule::grouped, i));
}

// Sub-blades: hinged on their blade, each at its place on it times the bloom
// (even slots while it blooms or folds, where it was left once bloomed).
void Fan::declare_subs(int i) {
  const FanParams& P = params_;
  Blade& b = blades_[i];
  const Stiffness spread = Stiffness::spring(P.spread_hz, P.spread_zeta);
  for (std::size_t j = 0; j < b.sub_body.size(); ++j) {
    const int q = world_.body(b.sub_body[j]).first;
    b.sub_pin.push_back(world_.add(Pivot{.p = q, .a = b.pivot, .b = b.tip, .t = sub_hinge()}, Stiffness::rigid(),
                                   rule(Rule::sub_hinged, i, true)));
    const float bloomed = rad(P.sub_first_deg + P.sub_open_deg * static_cast<float>(j));
    AngleRange slot = range(q, q + 1, 0, 0, b.bloom, bloomed, bloomed);
    slot.r0 = b.pivot, slot.r1 = b.tip;
    b.sub_slot.push_back(world_.add(slot, spread, rule(Rule::family, i, true)));
    const std::array<float, 2> at = folded_at();
    for (int k = 0; k < 2; ++k)  // folded, the family lies on the blade (see carried())
      b.sub_rider.push_back(world_.add_rider(q + k, b.pivot, b.tip, {at[k], 0}, rule(Rule::carried, i)));
  }
}

// While the fan opens or closes, a folded family is solved in the last
// light_iterations of the sweeps (FanParams::world): it trails its blade, which is its give
// (the flutter), and each of its records still has the last word on its own
// links (no hinge is left open). Its eight chained rods were two thirds of
// such a substep.
void Fan::lighten_family(int i) {
  const Blade& b = blades_[i];
  const int trailing = rule(Rule::trailing, i);
  for (std::size_t j = 0; j < b.sub_body.size(); ++j)
    for (ConstraintId id : {b.sub_rod[j], b.sub_pin[j], b.sub_slot[j]}) world_.lighten(id, trailing);
  for (ConstraintId id : b.sub_order) world_.lighten(id, trailing);
}

int Fan::add_blade_body(glm::vec2 pivot, float angle, float length, float inverse_mass, ConstraintId* rod) {
  const glm::vec2 xs[2] = {pivot, pivot + length * unit_at(angle)};
  const float ws[2] = {inverse_mass, inverse_mass};
  const int b = world_.add_body(xs, ws);
  const int p = world_.body(b).first;
  const ConstraintId id = world_.add(Distance{.a = p, .b = p + 1, .rest = length});
  if (rod) *rod = id;
  return b;
}

// --- intents ---------------------------------------------------------------------

Fan::Finger* Fan::finger(int id) {
  auto f = std::find_if(fingers_.begin(), fingers_.end(), [id](const Finger& f) { return f.id == id; });
  return id >= 0 && f != fingers_.end() ? &*f : nullptr;
}

bool Fan::finger_begin(int id, Part part, glm::vec2 p, std::int64_t t_us) {
  advance_to(t_us);
  const auto [a, b] = particles(part);
  if (id < 0 || a < 0 || finger(id) || !finite(p)) return false;
  auto free = std::find_if(fingers_.begin(), fingers_.end(), [](const Finger& f) { return f.id < 0; });
  const bool hinged = part.kind == Part::Kind::sub_blade || (part.kind == Part::Kind::blade && seated(part.blade));
  if (free == fingers_.end() || !grip(world_, free->grip, a, b, p, p, hinged)) return false;
  free->id = id, free->part = part;
  world_.conditions_changed();  // held, cover fingers, locked
  reorient(-1, t_us);  // the user takes over
  if (part.kind == Part::Kind::blade && blades_[part.blade].docking) land_all(part.blade);  // caught in flight
  if (part.kind == Part::Kind::cover && cover_fingers() == 2 && magic_ && !locked_) capture_lock();
  relink();
  arm_breaks();
  return true;
}

void Fan::finger_move(int id, glm::vec2 p, std::int64_t t_us) {
  advance_to(t_us);
  Finger* f = finger(id);
  if (!f || !finite(p)) return;
  move_grip(world_, f->grip, p);
  if (f->part.kind != Part::Kind::blade || !magic_ || grid_) return;
  const int i = f->part.blade;
  // Taken away, then brought back near its slot: it slots in now, and the
  // finger lets it go.
  if (attached(i) || blades_[i].docking || !came_back(i)) return;
  let_go(*f, {0, 0});
  dock(i, params_.dock_s, slot_angle(i));
}

// A loose blade's hinge near the ring again, after it has been away since it
// was torn off (so one just torn off does not slot straight back in).
bool Fan::came_back(int i) {
  Blade& b = blades_[i];
  const float away = glm::length(world_.x(b.pivot) - world_.x(ring_));
  if (away > 2 * params_.attach_px) b.strayed = true;
  return b.strayed && away < params_.attach_px;
}

void Fan::let_go(Finger& f, glm::vec2 v) {
  const Part part = f.part;
  release_grip(world_, f.grip, finite(v) ? v : glm::vec2{0, 0});
  f.id = -1;
  world_.conditions_changed();
  relink();
  arm_breaks();
  if (part.kind == Part::Kind::cover && cover_fingers() == 0) after_cover_release();
  if (part.kind != Part::Kind::cover) capture_group(false);  // the new grouping
  if (part.kind == Part::Kind::sub_blade) capture_family(part.blade, false);
}

void Fan::after_cover_release() {
  world_.get<ScalarGoal>(open_goal_).goal = open() >= 0.5f ? 1.0f : 0.0f;  // drift the rest of the way
  anchor_here();
  capture_group(spacing());  // evenly, where the spacing will put them; else where they are
  relink();
  arm_breaks();
}

void Fan::finger_end(int id, glm::vec2 p, glm::vec2 v, std::int64_t t_us) {
  advance_to(t_us);
  Finger* f = finger(id);
  if (!f) return;
  if (finite(p)) move_grip(world_, f->grip, p);
  const Part part = f->part;
  let_go(*f, v);
  if (part.kind != Part::Kind::blade || attached(part.blade) || blades_[part.blade].docking || grid_ || !magic_) return;
  const Blade& b = blades_[part.blade];
  const glm::vec2 hinge = world_.x(b.pivot), ring = world_.x(ring_);
  if (segment_distance(ring, hinge, world_.x(b.tip)) < params_.attach_px)  // brought back near the ring
    return dock(part.blade, params_.dock_s, slot_angle(part.blade));
  const ShotVerdict shot = judge_shot(hinge, finite(v) ? v : glm::vec2{0, 0}, ring, params_.damping_per_s, params_.aim);
  if (shot.capture) dock(part.blade, static_cast<float>(shot.arrive_s), slot_angle(part.blade));
}

bool Fan::set_lock(bool on, std::int64_t t_us) {
  advance_to(t_us);
  if (!magic_) return false;
  if (on && !locked()) capture_lock();
  locked_ = on;
  world_.conditions_changed();
  if (!locked()) capture_group(false);
  return true;
}

// The fan turns as a unit until the blade lies level, pointing the nearer
// way along the x axis: its label (drawn along it, never upside down) reads
// left to right.
bool Fan::reorient(int i, std::int64_t t_us) {
  advance_to(t_us);
  if (i < 0) {
    const bool was = reorient_ >= 0;
    reorient_ = -1;
    world_.conditions_changed();
    if (was) {  // the fan stays as turned
      anchor_here();
      capture_group(false);
    }
    return true;
  }
  if (!magic_ || grid_ || i >= blade_count() || !seated(i)) return false;
  const float cover = angle({Part::Kind::cover}), a = angle({Part::Kind::blade, i});
  const float level = std::cos(a) >= 0 ? 0.0f : kPi;
  const float goal = level - wrapped_difference(a, cover);
  aim(cover_turn_, goal);
  for (int k = 0; k < blade_count(); ++k)
    aim(blades_[k].turn, goal + wrapped_difference(angle({Part::Kind::blade, k}), cover));
  reorient_ = i;
  world_.conditions_changed();
  return true;
}

bool Fan::set_grid(bool on, std::int64_t t_us) {
  advance_to(t_us);
  if (!magic_) return false;
  if (on == grid_) return true;
  reorient(-1, t_us);
  const float cover = angle({Part::Kind::cover});
  if (on) capture_grid_rel(cover);
  for (int i = 0; i < blade_count(); ++i) {
    Blade& b = blades_[i];
    if (on) {
      land_all(i);
      seat(i, false);
      world_.get<ScalarGoal>(b.bloom_goal).goal = 0;
    } else {  // back into the fan as they were, or to their slots if it opens, closes or is closed
      dock(i, params_.grid_s, cover + (spacing() ? rad(params_.open_deg) * static_cast<float>(i + 1) * open() : b.grid_rel));
    }
  }
  grid_ = on;
  world_.conditions_changed();
  if (on) place_cells();
  relink();
  return true;
}

void Fan::resize(float width, float height, std::int64_t t_us) {
  advance_to(t_us);
  if (!(width > 0 && height > 0 && std::isfinite(width) && std::isfinite(height))) return;
  size_ = {width, height};
  place_cells();  // the grid re-flows, the edges move
  if (cover_fingers() == 0 && reorient_ < 0) anchor_here();  // a smaller screen keeps the rivet on it
}

void Fan::tap(Part part, std::int64_t t_us) {  // toggle a drift goal: open state or bloom
  advance_to(t_us);
  if (particles(part)[0] < 0 || !magic_) return;
  const bool cover = part.kind == Part::Kind::cover;
  // Opening or closing moves every blade off the slot a re-orient's springs
  // hold it at; left on, they fight the ordering. The re-orient ends here.
  if (cover) reorient(-1, t_us);
  ScalarGoal& g = world_.get<ScalarGoal>(cover ? open_goal_ : blades_[part.blade].bloom_goal);
  g.goal = g.goal > 0.5f ? 0.0f : 1.0f;
  if (!cover && g.goal > 0.5f) blades_[part.blade].bloomed_at = ++blooms_, capture_family(part.blade, true);
  if (cover) capture_group(true);
}

bool Fan::set_magic(bool on, std::int64_t t_us) {
  advance_to(t_us);
  if (on == magic_) return true;
  if (!on) {
    set_grid(false, t_us);
    reorient(-1, t_us);
    locked_ = false;
  }
  magic_ = on;
  world_.conditions_changed();
  apply_magic();
  return true;
}

void Fan::advance_to(std::int64_t t_us) {
  world_.advance_to_us(t_us, [this] { on_step(); });
}

bool Fan::at_rest() const {
  auto busy = [this](const Blade& b) { return b.docking || flying(world_, b.flight); };
  const bool touched = std::any_of(fingers_.begin(), fingers_.end(), [](const Finger& f) { return f.id >= 0; });
  return !touched && std::none_of(blades_.begin(), blades_.end(), busy) && leaving_.empty() &&
         !flying(world_, relayout_) && world_.at_rest();
}

}  // namespace fandeck
