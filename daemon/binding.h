// The binding: gestures on the fan's parts become the fan's intents.
//
//   drag on a blade or the cover   -> a super-strength grab that follows the finger
//   release (drag_end / flick)     -> the grab ends with the release velocity
//                                     (on a detached blade: the lucky shot)
//   tap on the cover / a category  -> open or close the fan / bloom or fold it
//   two fingers held on the cover  -> the lock; both fingers then grab the
//                                     cover, so the pair moves and turns the fan
//   double tap on a category blade -> re-orient the fan to it
//   long press on the cover        -> grid on / off
//   cover held + blade pulled away -> the resting finger grips the cover when
//                                     the blade drag begins, and the fan detaches
//                                     the blade once it is pulled far enough
//
// Parts are ints for the recogniser: -1 nothing, 0 the cover, 1 + i the
// category blade i, 1000 * (1 + i) + j sub-blade j of category i.
#pragma once

#include <map>
#include <vector>

#include <glm/vec2.hpp>

#include "gestures/gesture.h"
#include "gestures/touch_frame.h"
#include "gestures/recognizer.h"
#include "physics/fan.h"

namespace fandeck {

int part_code(const Part& p);
Part part_of(int code);
Bindings bindings_of(int code);  // what each kind of part responds to

class Binding {
 public:
  explicit Binding(Fan& fan) : fan_(fan) {}

  // Every `fan_t_us` is on the fan's clock, which the Table owns (it runs
  // behind the events' clock by the idle time skipped; see Table::fan_time).
  //
  // Latest screen position of every contact (the binding grabs with real
  // finger positions, not only the gesture's summary).
  // `part` is where the contact landed (the recogniser's hit test).
  void track(const Contact& c, glm::vec2 screen_px, int part, std::int64_t fan_t_us);
  void apply(const Gesture& g, glm::vec2 screen_size, std::int64_t fan_t_us);
  // Once per frame, after the gestures: fingers holding the cover follow
  // their contacts.
  void frame(std::int64_t fan_t_us);

 private:
  struct Touch {
    glm::vec2 at{0, 0};
    int part = -1;
    bool holding = false;  // a fan finger on the cover that is not a drag
  };
  void hold_cover(std::int32_t id, Touch& t, std::int64_t fan_t_us);

  Fan& fan_;
  std::map<std::int32_t, Touch> contacts_;  // id -> where it is, what it landed on
  std::vector<std::int32_t> pair_;          // the two contacts of a cover lock
};

}  // namespace fandeck
