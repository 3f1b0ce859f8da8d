// Feeding a recorded frame stream to the recogniser in time order: the
// recogniser's timeouts (long press, hold, the double-tap window) fire at
// their own deadlines between frames, exactly as they would live.
#pragma once

#include <vector>

#include "gestures/recognizer.h"

namespace fandeck {

// Fires every deadline up to and including t_us, then returns.
void tick_until(Recognizer& r, std::int64_t t_us, std::vector<Gesture>& out);

// All the gestures of a frame stream, with the trailing timeouts flushed.
std::vector<Gesture> recognise_all(Recognizer& r, const std::vector<TouchFrame>& frames);

}  // namespace fandeck
