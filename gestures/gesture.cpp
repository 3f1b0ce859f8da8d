#include "gestures/gesture.h"

namespace fandeck {

std::string_view to_string(GestureType type) {
  switch (type) {
    case GestureType::tap: return "tap";
    case GestureType::double_tap: return "double_tap";
    case GestureType::long_press: return "long_press";
    case GestureType::drag_begin: return "drag_begin";
    case GestureType::drag_move: return "drag_move";
    case GestureType::drag_end: return "drag_end";
    case GestureType::flick: return "flick";
    case GestureType::hold2_begin: return "hold2_begin";
    case GestureType::hold2_move: return "hold2_move";
    case GestureType::hold2_end: return "hold2_end";
    case GestureType::cancel: return "cancel";
  }
  return "unknown";
}

}  // namespace fandeck
