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
//   cover held + blade pulled away -> the fan detaches the blade (it is told
//                                     each frame whether a finger rests on the cover)
//
// Parts are ints for the recogniser: -1 nothing, 0 the cover, 1 + i the
// category blade i, 1000 * (1 + i) + j sub-blade j of category i.
#pragma once

#include <map>
#include <vector>

#include <glm/vec2.hpp>

#include "gestures/gesture.h"
#include "gestures/recognizer.h"
#include "physics/fan.h"

namespace fandeck {

int part_code(const FanPart& p);
FanPart part_of(int code);
Bindings bindings_of(int code);  // what each kind of part responds to

class Binding {
 public:
  explicit Binding(Fan& fan) : fan_(fan) {}

  // Latest screen position of every contact (the binding grabs with real
  // finger positions, not only the gesture's summary).
  void track(std::int32_t id, glm::vec2 screen_px, bool lifted);
  void apply(const Gesture& g, glm::vec2 screen_size);
  // Once per frame, after the gestures: fingers of held pairs follow their
  // contacts; the fan learns whether a finger rests on the cover.
  void frame(std::size_t fingers_on_cover);

 private:
  Fan& fan_;
  std::map<std::int32_t, glm::vec2> contacts_;  // id -> screen px
  std::vector<std::int32_t> pair_;              // the contacts grabbing the locked cover
};

}  // namespace fandeck
