// Scene 4: the small jerk while a blade is torn off with the cover held, and
// the lucky shot that docks a tossed blade.
#include <cmath>

#include "bench/fan/rig.h"

namespace fandeck::bench {

namespace {

// A finger (9) holds the cover while another (1) pulls blade `b`, gripped
// near its tip, straight out from the ring at 960 px/s for `carry_px`; then
// the cover's finger lifts. The blade's finger stays down. `each` runs after
// every step. Returns whether the blade came off.
bool tear_off(Rig& rig, int b, float carry_px, const std::function<void()>& each = {}) {
  const glm::vec2 hold = rig.on(kCover, 0.5f);
  rig.fan.finger_begin(9, kCover, hold, rig.t);
  const glm::vec2 g = rig.on(blade(b), 0.9f), out = glm::normalize(g - rig.ring());
  rig.fan.finger_begin(1, blade(b), g, rig.t);
  const int steps = static_cast<int>(carry_px / 8);
  for (int k = 1; k <= steps; ++k) {
    rig.t += kStep;
    rig.fan.finger_move(1, g + 8.0f * static_cast<float>(k) * out, rig.t);
    rig.fan.finger_move(9, hold, rig.t);
    if (each) each();
  }
  rig.fan.finger_end(9, hold, {0, 0}, rig.t);
  return !rig.fan.attached(b);
}

}  // namespace

// Peak rivet displacement and cover turn from the tear until the fan rests
// again (the blade let go where it was carried).
void measure_detach(Json& out) {
  Rig rig;
  const glm::vec2 ring0 = rig.ring();
  const float cover0 = rig.fan.angle(kCover);
  float jerk = 0, turn = 0;
  auto watch = [&] {
    jerk = std::max(jerk, glm::length(rig.ring() - ring0));
    turn = std::max(turn, std::abs(to_deg(wrapped_difference(rig.fan.angle(kCover), cover0))));
  };
  const bool torn = tear_off(rig, 6, 240, watch);
  rig.fan.finger_end(1, rig.on(blade(6), 0.9f), {0, 0}, rig.t);
  rig.settle(5, watch);
  out["detach_torn_off"] = torn;
  out["detach_jerk_px"] = jerk;
  out["detach_cover_turn_deg"] = turn;
  out["detach_rivet_offset_after_px"] = glm::length(rig.ring() - ring0);  // it comes back?
}

// Share of tosses that end re-attached, per aim error: blades on the left,
// top and right torn off and carried out, tossed at three speeds, the error
// to either side of the line from the blade's hinge to the ring.
void measure_lucky_shot(Json& out) {
  Json pct = Json::array();
  for (float aim : {0.0f, 20.0f, 35.0f, 60.0f}) {
    int docked = 0, tosses = 0;
    for (int b : {3, 6, 9})
      for (float speed : {900.0f, 1400.0f, 2000.0f})
        for (float side : {-1.0f, 1.0f}) {
          Rig rig;
          ++tosses;
          if (!tear_off(rig, b, 200)) continue;  // not torn off: a miss
          const glm::vec2 hinge = rig.pivot(blade(b));
          const float toward = direction_angle(rig.ring() - hinge) + side * deg(aim);
          rig.t += kStep;
          rig.fan.finger_end(1, rig.on(blade(b), 0.9f), speed * unit_at(toward), rig.t);
          rig.run(2);
          docked += rig.fan.attached(b);
        }
    pct.push_back(100.0 * docked / tosses);
  }
  out["lucky_shot_capture_pct_at_0_20_35_60_deg"] = pct;
}

}  // namespace fandeck::bench
