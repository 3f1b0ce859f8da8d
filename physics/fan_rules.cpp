// Fan: the conditions of the constraint table, and the links between
// neighbours that attach and detach change (who follows whom, what is kept).
#include <algorithm>
#include <array>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

namespace fandeck {

namespace {
float rad(float deg) { return deg * kPi / 180; }
}  // namespace

int Fan::cover_fingers() const {
  auto on = [](const Finger& f) { return f.id >= 0 && f.part.kind == Part::Kind::cover; };
  return static_cast<int>(std::count_if(fingers_.begin(), fingers_.end(), on));
}

bool Fan::held(Part part) const {
  auto on = [part](const Finger& f) { return f.id >= 0 && f.part == part; };
  return std::any_of(fingers_.begin(), fingers_.end(), on);
}

bool Fan::held_family(int i) const {
  auto on = [i](const Finger& f) { return f.id >= 0 && f.part.kind == Part::Kind::sub_blade && f.part.blade == i; };
  return std::any_of(fingers_.begin(), fingers_.end(), on);
}

// The open-state spacing acts while the fan opens or closes, or rests closed
// (the paper's OpenState < 1); open and at rest, blades go where they are put.
bool Fan::spacing() const {
  return open() < 0.999f || world_.get<ScalarGoal>(open_goal_).goal < 0.5f;
}

// What a rule reads besides the world (magic_, locked_, grid_, reorient_,
// the fingers, a blade's docking) is written only where the fan then calls
// world_.conditions_changed(): an asleep world re-reads its conditions only
// when told, or when something in it was written.
bool Fan::holds(Rule r, int i) const {
  auto blooming = [&] {
    return world_.scalar(blades_[i].bloom) < 0.999f || world_.get<ScalarGoal>(blades_[i].bloom_goal).goal < 0.5f;
  };
  switch (r) {
    case Rule::ordered: return magic_ && seated(i);
    // A sub-blade's two gaps from the one before it: the minimum gap keeps
    // their order, the maximum gap holds it near while the family blooms or
    // folds; one record (sub_gaps) where both hold, each alone where only it
    // does. No minimum gap in the grid, where the family folds onto its
    // blade as it flies: bloomed families folding in flight fought the pull
    // to their cells at the engine's speed cap for minutes (bench-soak
    // --seed 6). Nor on a torn-off bloomed blade unless a finger leafs the
    // family (its slots hold it): flung, one spun on at 2 850 px/s for
    // minutes against the air's damping, fed by them (bench-soak --seed 4:
    // with them off it stopped within 1.5 s). (Dropping them from a loose
    // blooming family's sub_gaps too, for symmetry, left 11 soak visits
    // moving in 40 days against 5: not done.)
    // A tangled family (let go out of order) has no gaps out of the grid
    // till its slots bring it home.
    case Rule::sub_min_gap:
      return magic_ && !grid_ && !blooming() && (seated(i) || held_family(i)) && in_order(i);
    case Rule::sub_max_gap: return magic_ && grid_ && blooming();
    case Rule::sub_gaps: return magic_ && !grid_ && blooming() && in_order(i);
    case Rule::spacing: return magic_ && seated(i) && spacing();
    case Rule::grouped:
      return magic_ && seated(i) && !spacing() && !locked() && !grid_ && reorient_ < 0 && !held({Part::Kind::blade, i});
    case Rule::locked: return locked() && seated(i);
    case Rule::turning: return reorient_ >= 0 && (i < 0 || seated(i));
    // A flight home may leave the screen; in the grid the pull to its cell
    // (inside the screen) owns a blade: an 8 Hz edge on a blade that starts
    // 500 px outside it kicked it in at 10^4 px/s, against the flight.
    case Rule::loose: return !seated(i) && !blades_[i].docking && !grid_;
    case Rule::grid: return grid_;
    case Rule::blooming: return magic_ && blooming();
    // Bloomed, sub-blades keep their places on the blade (the rivet's
    // friction): with none, a quick turn of the fan (a re-orient) whirled
    // them round the blade, half a turn off, where folding them fought the
    // ordering for ever. A finger on one frees the family to leaf it. In the
    // grid the family lies folded on its blade (place_cells): a slot left
    // on there, bloomed, fought that pull for ever (bench-soak: 42 of 56
    // visits left moving in 40 days).
    case Rule::family: return magic_ && !grid_ && (blooming() || !held_family(i));
    case Rule::anchored: return cover_fingers() == 0 && reorient_ < 0;
    case Rule::pinned: return cover_fingers() == 0;
    case Rule::sub_hinged: return true;
    case Rule::carried: return carried_now(i);
    case Rule::trailing: return trailing(i);
  }
  return false;
}

// A folded family while the fan opens or closes: it trails its blade, solved
// in the last sweeps only (lighten_family). (With its sub-blades' orderings
// off as well, as if they swung as one, a tap-open took 1.34 s to rest: they
// fan out as they trail.) Not while a hand turns the cover: blades whose
// families sit out the first sweeps weigh less there, so the cover's maximum
// gap swung them along instead of opening the fan (a quick turn of a closed
// fan's cover left it half open, at twice the kinetic energy).
bool Fan::trailing(int i) const {
  return spacing() && cover_fingers() == 0 && !held_family(i) && !expanded(i) &&
         world_.scalar(blades_[i].bloom) < 1e-3f;
}

// A folded family lies flat on its blade: once both are asleep there, its
// sub-blades ride the blade (World::add_rider) instead of being solved:
// eight rods per blade, to the 8 sweeps such chains need, were three
// quarters of a moving fan's step. A bloom, a finger on a sub-blade, or the
// fan opening or closing ends the ride, from where the blade took them, at
// its velocity: as the spacing springs swing every blade at once, the
// families' give is the blades' flutter (solved, the last blade swings 5.7
// degrees past its slot; carried, 1.1).
bool Fan::carried(int i) const {
  const Blade& b = blades_[i];
  if (b.sub_rider.empty() || held_family(i) || spacing() || expanded(i) || world_.scalar(b.bloom) > 0) return false;
  return world_.riding(b.sub_rider[0]) || stacked(i);
}

// The blade and its family asleep, every sub-blade within half a pixel of
// its folded place: getting on snaps it there, which nobody sees. Only
// asleep: a carried family does not weigh on its blade (World::add_rider),
// so getting on while the blade still moved took the family's drag off it
// and kicked it (a fan opened by a tap came to rest 0.17 s later).
bool Fan::stacked(int i) const {
  const Blade& b = blades_[i];
  if (!world_.asleep(b.pivot) || !world_.asleep(b.tip)) return false;
  const glm::vec2 a = world_.x(b.pivot), e = world_.x(b.tip) - a;
  const std::array<float, 2> at = folded_at();
  for (int sb : b.sub_body) {
    const int q = world_.body(sb).first;
    for (int k = 0; k < 2; ++k) {
      const glm::vec2 dx = world_.x(q + k) - (a + at[k] * e);
      if (!world_.asleep(q + k) || glm::dot(dx, dx) > 0.25f) return false;
    }
  }
  return true;
}

// One condition per rule and blade, shared by every constraint under it: the
// world reads each once a substep (not once per sub-blade, hold and edge).
int Fan::rule(Rule r, int i, bool of_family) {
  const auto [at, added] = rules_.try_emplace({r, i, of_family}, -1);
  if (added)
    at->second =
        world_.add_condition([this, r, i, of_family](const World&) { return holds(r, i) && !(of_family && carried_now(i)); });
  return at->second;
}

// carried(i) for the conditions being read: the family's four rules each ask.
bool Fan::carried_now(int i) const {
  const Blade& b = blades_[static_cast<std::size_t>(i)];
  if (b.carried_reading != world_.readings()) b.carried = carried(i), b.carried_reading = world_.readings();
  return b.carried;
}

// Ordering links each attached blade to the previous attached one (the
// cover for the first); the spacing measures from the cover, by
// rank. While a finger holds the cover, the first blade's minimum gap and
// slot spring also push the open state, so turning the cover opens or
// closes the fan. Its maximum gap does not: a rigid shove on the weightless
// open state, as a jerked cover left a closed stack, threw the open state
// and (through the spans, scaled by it) the cover about, off the screen.
void Fan::relink() {
  int p = ring_, q = cover_tip_, rank = 0;
  const bool pushing = magic_ && cover_fingers() > 0;
  for (int i = 0; i < blade_count(); ++i) {
    Blade& b = blades_[i];
    if (!seated(i)) continue;
    for (ConstraintId id : {b.gap_min, b.gap_max}) {
      AngleRange& o = world_.get<AngleRange>(id);
      o.r0 = p, o.r1 = q, o.push_scalar = pushing && rank == 0 && id == b.gap_min;
    }
    // From the cover the first blade may go nearly all the way round (the
    // span stops it); between blades a gap stays under half a turn (by the
    // minimum gap, as from the cover), where "in order" still means something.
    world_.get<AngleRange>(b.gap_min).hi = (rank == 0 ? kTwoPi : kPi) - rad(params_.min_deg);
    AngleRange& s = world_.get<AngleRange>(b.spread);
    s.lo_per_scalar = s.hi_per_scalar = rad(params_.open_deg) * static_cast<float>(rank + 1);
    s.push_scalar = pushing && rank == 0;
    p = b.pivot, q = b.tip, ++rank;
  }
  // From the cover, blade k of n keeps room for the k before it and the
  // n - k after: the gap it may not cross is n + 1 minimum gaps wide.
  for (int i = blade_count() - 1, after = 1; i >= 0; --i) {
    if (!seated(i)) continue;
    AngleRange& s = world_.get<AngleRange>(blades_[i].span);
    s.hi = kTwoPi - rad(params_.min_deg) * static_cast<float>(after++);
    s.lo_per_scalar = rad(params_.min_deg) * static_cast<float>(rank - after + 2);
  }
  weigh_held();
}

// Super strength in the ordering: a held blade or sub-blade pushes its
// neighbours aside (see AngleRange::held_q). The cover is never held here.
void Fan::weigh_held() {
  auto weigh = [this](ConstraintId id, bool q, bool r) {
    const AngleRange& o = std::as_const(world_).get<AngleRange>(id);  // read first: an edit wakes
    if (o.held_q == q && o.held_r == r) return;
    AngleRange& e = world_.get<AngleRange>(id);
    e.held_q = q, e.held_r = r;
  };
  bool before = false;  // the previous attached blade
  for (int i = 0; i < blade_count(); ++i) {
    const Blade& b = blades_[i];
    const bool mine = held({Part::Kind::blade, i});
    if (seated(i)) {
      weigh(b.gap_min, mine, before), weigh(b.gap_max, mine, before), weigh(b.span, mine, false);
      before = mine;
    }
    bool up = mine;  // the sub-blade before, or the blade itself
    for (std::size_t k = 0; 3 * k + 2 < b.sub_order.size(); ++k) {
      const bool sub = held({Part::Kind::sub_blade, i, static_cast<int>(k)});
      for (std::size_t g = 3 * k; g < 3 * k + 3; ++g) weigh(b.sub_order[g], sub, up);
      up = sub;
    }
  }
}

// Grouping: each attached blade's goal is the angle it is at now (the
// user's configuration) or its even slot from the cover (the fan is
// opening). The goals are made to keep the order and the minimum gap from
// the cover round (a blade pressed within the gap's slop is aimed just
// outside it), so at the goals the ordering has nothing to correct and the
// fan can sleep.
void Fan::capture_group(bool even) {
  const float gap = rad(params_.min_deg), cover = angle({Part::Kind::cover});
  std::vector<std::pair<int, float>> goals;  // attached blades in order, from the cover
  for (int i = 0; i < blade_count(); ++i) {
    if (!seated(i)) continue;
    float a = wrapped_difference(angle({Part::Kind::blade, i}), cover);
    if (even) a = rad(params_.open_deg) * static_cast<float>(goals.size() + 1);
    goals.emplace_back(i, a < 0 ? a + kTwoPi : a);
  }
  const int n = static_cast<int>(goals.size());
  float prev = 0;
  for (int k = 0; k < n; ++k) {  // room from the cover and from the one before...
    float& a = goals[k].second;
    a = std::max(a, prev + gap);
    prev = a;
  }
  float next = kTwoPi;
  for (int k = n - 1; k >= 0; --k) {  // ...and for the ones after, back round to the cover
    float& a = goals[k].second;
    a = std::min(a, next - gap);
    next = a;
    aim(blades_[goals[k].first].group, cover + a);
  }
}

// A family's places on its blade, per unit of bloom: the even slots (a new
// bloom), or where its sub-blades are (let go, bloomed), kept in order and
// a minimum gap apart as the ordering will hold them.
//
// Let go out of order (a sub-blade leafed round the back of the rivet, past
// the half turn where the ordering's measure wraps, lies behind the one
// before it), the family is tangled: each gap, satisfied the wrong way
// round, pushed the next sub-blade along as the slot pulled this one home,
// and the family fought itself for minutes at 100 px/s and more
// (bench-soak --seed 17, visit 16). Its orderings then wait till the slots
// alone have brought every sub-blade home (untangle), passing the others as
// cards swing back on a rivet. Behind means by more than 10 degrees: a
// family merely squeezed by a finger (closer than the minimum gap) is in
// order.
void Fan::capture_family(int i, bool even) {
  const FanParams& P = params_;
  Blade& b = blades_[i];
  even = even || world_.scalar(b.bloom) < 0.999f;  // still opening: the bloom's own spacing
  const float blade = angle({Part::Kind::blade, i}), gap = rad(P.sub_min_deg);
  float prev = 0, before = 0;  // the slot and the angle of the one before (the blade for the first)
  bool tangled = false;
  for (std::size_t j = 0; j < b.sub_slot.size(); ++j) {
    float a = rad(P.sub_first_deg + P.sub_open_deg * static_cast<float>(j));
    if (!even) {
      const float at = wrapped_difference(angle({Part::Kind::sub_blade, i, static_cast<int>(j)}), blade);
      tangled = tangled || at < before - rad(10);
      a = std::clamp(at, std::min(prev + gap, kPi), kPi);
      before = at;
    }
    AngleRange& s = world_.get<AngleRange>(b.sub_slot[j]);
    s.lo_per_scalar = s.hi_per_scalar = prev = a;
  }
  if (!even && tangled != b.tangled) b.tangled = tangled, world_.conditions_changed();
}

bool Fan::in_order(int i) const { return !blades_[i].tangled || held_family(i); }

void Fan::untangle(int i) {
  Blade& b = blades_[i];
  if (!b.tangled || held_family(i)) return;
  const float blade = angle({Part::Kind::blade, i}), bloom = world_.scalar(b.bloom);
  for (std::size_t j = 0; j < b.sub_slot.size(); ++j) {
    const AngleRange& s = world_.get<AngleRange>(b.sub_slot[j]);
    const float at = wrapped_difference(angle({Part::Kind::sub_blade, i, static_cast<int>(j)}), blade);
    if (std::abs(wrapped_difference(at, s.lo + s.lo_per_scalar * bloom)) > rad(2)) return;
  }
  b.tangled = false;
  world_.conditions_changed();
}

void Fan::capture_lock() {
  const float cover = angle({Part::Kind::cover});
  for (int i = 0; i < blade_count(); ++i)
    aim(blades_[i].lock, wrapped_difference(angle({Part::Kind::blade, i}), cover));
}

// Table friction holds the cover where it was left, but never with its rivet
// off the screen (half a blade's width in): a cover dragged by its far end
// to the edge leaves the rivet outside, and a fan left there can be pushed
// out of reach. Let go there, it slides back in, turned as it was.
// After a tear, a fan still within the jerk's reach of where it stood goes
// back there (not if the cover's finger has since moved it).
void Fan::anchor_here() {
  const float m = 0.5f * params_.blade_width;
  const bool back = flinched_ && glm::length(world_.x(ring_) - flinch_from_[0]) <= 2 * params_.detach_px;
  flinched_ = false;
  const glm::vec2 x = back ? flinch_from_[0] : world_.x(ring_);
  const glm::vec2 in = glm::clamp(x, glm::vec2{m, m}, glm::max(size_ - m, glm::vec2{m, m})) - x;
  for (int k = 0; k < 2; ++k) world_.get<PointGoal>(anchor_[k]).goal = (back ? flinch_from_[k] : world_.x(ring_ + k)) + in;
}

void Fan::aim(ConstraintId id, float angle) {  // an angle spring's goal
  AngleRange& r = world_.get<AngleRange>(id);
  r.lo = r.hi = angle;
}

// A hinge tears only where a finger pulls its blade while another holds the
// cover (scene 4); never in scene 0 or the grid.
void Fan::arm_breaks() {
  const bool cover = magic_ && !grid_ && cover_fingers() > 0;
  bool armed = false;
  for (int i = 0; i < blade_count(); ++i) {
    auto pulls = [i](const Finger& f) { return f.id >= 0 && f.part == Part{Part::Kind::blade, i}; };
    const bool pulled = cover && std::any_of(fingers_.begin(), fingers_.end(), pulls);
    armed = armed || (pulled && seated(i));
    Hinge& h = world_.get<Hinge>(blades_[i].hinge);
    if (h.break_px != (pulled ? params_.detach_px : 0.0f)) h.break_px = pulled ? params_.detach_px : 0.0f;
    // Only a pull that can tear tugs at the hinge; any other swings the blade.
    for (const Finger& f : fingers_) {
      if (!pulls(f)) continue;
      Grab& g = world_.get<Grab>(f.grip);
      const GrabHold hold = g.hold == GrabHold::free ? GrabHold::free : pulled ? GrabHold::tug : GrabHold::swing;
      if (g.hold != hold) g.hold = hold;
    }
  }
  // Where the fan stands as a tear is armed is where its jerk springs back to.
  if (armed && !armed_) flinch_from_ = {world_.x(ring_), world_.x(cover_tip_)};
  armed_ = armed;
}

void Fan::seat(int i, bool on) {
  Blade& b = blades_[i];
  world_.enable(b.hinge, on);
  b.was_seated = on;
  arm_breaks();
}

// The hinge broke: the blade is free under the finger, and the fan, jerked
// toward the tear by the hinge's pull, springs back: it glides home (air
// damping takes |v| / damping px) and, let go, the table holds it there.
// The pull's own momentum kept on gliding, and the fan ended ~30 px off.
void Fan::torn(int i) {
  Blade& b = blades_[i];
  b.was_seated = b.strayed = false;
  for (Finger& f : fingers_)
    if (f.id >= 0 && f.part == Part{Part::Kind::blade, i}) world_.get<Grab>(f.grip).hold = GrabHold::free;
  world_.set_body_velocity(cover_body_, params_.damping_per_s * (flinch_from_[0] - world_.x(ring_)));
  flinched_ = true;
  relink();
  capture_group(false);
}

// Scene 0 or magic: the grip's strength, the cover's weight and the
// breaking hinges follow; every other constraint reads magic as a condition.
void Fan::apply_magic() {
  const Stiffness g = magic_ ? grip_strength() : Stiffness::spring(6, 0.7f);
  for (Finger& f : fingers_) world_.set_stiffness(f.grip, g);
  world_.set_inverse_mass(ring_, magic_ ? params_.ring_inverse_mass : params_.blade_inverse_mass);
  world_.set_inverse_mass(cover_tip_, magic_ ? params_.cover_inverse_mass : params_.blade_inverse_mass);
  relink();
  arm_breaks();
  capture_group(false);
}

}  // namespace fandeck
