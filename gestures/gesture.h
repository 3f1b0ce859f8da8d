// Gesture: what the recogniser decided, one value per event.
//
// Flat and JSON-friendly: every field is a number or a list of ids, so the
// daemon can print it or bind it without knowing the recogniser's states.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace fandeck {

enum class GestureType : std::uint8_t {
  tap,
  double_tap,
  long_press,
  drag_begin,
  drag_move,
  drag_end,
  flick,
  hold2_begin,
  hold2_move,
  hold2_end,
  cancel,
};

// Exactly the names of the `fandeck gestures` output: "tap", "double_tap", ...
std::string_view to_string(GestureType type);

struct Gesture {
  GestureType type = GestureType::tap;
  std::int64_t t_us = 0;        // when it was decided: the frame's time, or for a
                                // timeout (long press, hold, a tap whose double-tap
                                // window closed) the deadline itself
  std::int64_t t_start_us = 0;  // when the gesture's first contact landed
  int part = -1;                // the hit-test part the contacts landed on
  std::vector<std::int32_t> contacts;  // tracking ids, the lead first

  // Position: tap and long_press where the finger landed; double_tap where
  // the first tap landed (as Android's onDoubleTap); drag_* the finger now;
  // hold2_* the centre of the pair now.
  double x_mm = 0, y_mm = 0;
  double nx = 0, ny = 0;  // normalised [0, 1]: screen x = nx * width
  // Where the gesture's contacts landed (the lead, or the pair's centre).
  double x0_mm = 0, y0_mm = 0;
  double nx0 = 0, ny0 = 0;

  // Velocity: drag_move the live estimate, drag_end and flick the release
  // velocity (zero when the finger stopped before lifting), hold2_* the
  // pair's centre. Zero for the others.
  double vx_mm_s = 0, vy_mm_s = 0;
  double vnx_s = 0, vny_s = 0;  // normalised units per second

  // hold2_move / hold2_end: the pair's motion since hold2_begin.
  double dx_mm = 0, dy_mm = 0;
  double dnx = 0, dny = 0;
  double rotation_rad = 0;  // accumulated (may pass +-pi), measured in mm with
                            // y down, so positive is clockwise on screen
  double scale = 1;         // distance between the pair / distance at begin
};

}  // namespace fandeck
