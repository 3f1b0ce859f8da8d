// TouchFrame: what the touch surface reported at one SYN_REPORT.
//
// Produced by the MT decoder in daemon/ (from recordings, libevdev or
// libinput), consumed by gestures::Recognizer. It lives here, with its first
// consumer, because gestures/ may not include daemon/: the dependency arrow
// points from daemon down to gestures.
#pragma once

#include <cstdint>
#include <vector>

namespace fandeck {

enum class ContactState : std::uint8_t {
  down,  // landed in this frame
  move,  // already down; listed whether or not it moved
  up,    // lifted (or was cancelled) in this frame
};

struct Contact {
  std::int32_t id = 0;    // stable for the contact's life; from ABS_MT_TRACKING_ID
                          // where the device has it, otherwise assigned
  std::int32_t slot = 0;  // kernel slot (protocol B), or assigned index
  ContactState state = ContactState::down;
  bool palm = false;       // MT_TOOL_PALM: not a finger, never a gesture
  bool cancelled = false;  // with state up: the system took the touch away
                           // (libinput TOUCH_CANCEL, SYN_DROPPED loss)
  std::int32_t x = 0, y = 0;   // device units
  double x_mm = 0, y_mm = 0;   // millimetres from the axis minimum
  double nx = 0, ny = 0;       // normalised to [0, 1] over the axis range
};

struct TouchFrame {
  std::int64_t t_us = 0;  // the events' own timestamp, microseconds
  std::vector<Contact> contacts;  // every contact down during the frame
};

// Physical size of the touch surface, for thresholds in millimetres.
struct SurfaceSize {
  double width_mm = 0, height_mm = 0;
};

}  // namespace fandeck
