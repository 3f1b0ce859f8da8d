// Fan: flights home. A blade docks by telekinesis from where (and how fast)
// it is, lands when it arrives; each step reads what the last one set off
// (a hinge that broke, a flight that arrived).
#include "physics/angle.h"
#include "physics/fan.h"
#include "physics/fan_carry.h"

namespace fandeck {

// Telekinesis by deadline from where (and how fast) the blade is now.
void Fan::dock(int i, float seconds, float angle) {
  Blade& b = blades_[i];
  b.docking = true;
  world_.conditions_changed();  // loose
  fly_body(world_, b.flight, {world_.x(ring_), angle}, seconds);
  // A folded family flies with it, folded; a bloomed one (bloomed in the
  // grid, or torn off bloomed) comes on its hinges and slots: flown to the
  // folded place while its slots held it bloomed, the deadline won at the
  // end by moving sub-blades 150 px a sweep, and the fan flew apart at the
  // speed cap (bench-soak: every few hours).
  if (expanded(i)) return;
  const glm::vec2 hinge = world_.x(ring_) + sub_hinge() * params_.blade_length * unit_at(angle);
  for (const Flight& f : b.sub_flight) fly_body(world_, f, {hinge, angle}, seconds);
}

void Fan::land_all(int i) {
  Blade& b = blades_[i];
  land(world_, b.flight);
  for (const Flight& f : b.sub_flight) land(world_, f);
  b.docking = false;
  world_.conditions_changed();
}

// After each step: a hinge that broke is a blade torn off; a docking blade
// that arrived is seated on the ring; a loose blade no finger holds that
// has been away and lies near the ring again (the fan was brought to it, or
// it coasted there) slots in, as one brought back by hand does; a tangled
// family that its slots brought home is in order again.
void Fan::on_step() {
  Carry::step(*this);
  for (int i = 0; i < blade_count(); ++i) {
    Blade& b = blades_[i];
    if (!seated(i)) {
      if (b.was_seated) torn(i);
      if (!b.docking && magic_ && !grid_ && !held({Part::Kind::blade, i}) && came_back(i))
        dock(i, params_.dock_s, slot_angle(i));
    }
    untangle(i);
    if (b.docking && arrived(world_, b.flight)) {
      land_all(i);
      seat(i, true);
      relink();
      capture_group(false);
    }
  }
}

}  // namespace fandeck
