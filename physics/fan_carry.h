// Fan::Carry: how a reloaded fan takes over the running one (fan_adopt.cpp).
// Internal to the fan's implementation (fan.cpp and fan_layout.cpp call it).
#pragma once

#include "physics/fan.h"

namespace fandeck {

struct Fan::Carry {
  // Most of the way in these times: a new blade flies from the cover into
  // its slot, a removed one off the screen, the fan to a new ring and size.
  static constexpr float lay_in_s = 0.5f, leave_s = 0.6f, relayout_s = 0.8f;

  // `f` is freshly built (under magic, at its home layout); it takes over
  // `old`'s state: the cover, every blade `old` has by label, the open
  // state, blooms, lock and grid.
  static void adopt(Fan& f, const Fan& old);
  static void step(Fan& f);  // after each step: departures that arrived go, a relayout lands
  static void snapshot(const Fan& f, FanSnapshot& s);  // the departing blades, where they are

 private:
  static void place(Fan& f, int p, const Fan& old, int q);  // a body's two particles where old's are
  static void keep_blade(Fan& f, int i, const Fan& old, int j);
  static void fold_at_cover(Fan& f, int i);
  static std::vector<float> slots(const Fan& f, const std::vector<bool>& fresh);
  static void lay_in(Fan& f, int i, glm::vec2 ring, float angle, float seconds);
  static void leave(Fan& f, const Fan& old, const std::vector<int>& bodies, BladeSnapshot look);
  static glm::vec2 relayout(Fan& f, const Fan& old);
};

}  // namespace fandeck
