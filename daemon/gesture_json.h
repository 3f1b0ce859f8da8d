// Gesture as the one-line JSON of `fandeck gestures` and of the control
// socket's `subscribe`: positions in screen pixels for a given screen size
// (full-screen mapping of the normalised position), velocities in px/s.
#pragma once

#include <nlohmann/json.hpp>

#include "gestures/gesture.h"

namespace fandeck {

struct ScreenSize {
  int width = 1920, height = 1080;
};

nlohmann::ordered_json to_json(const Gesture& g, ScreenSize screen);

}  // namespace fandeck
