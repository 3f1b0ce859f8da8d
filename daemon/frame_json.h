// TouchFrame as the one-line JSON that `fandeck frames` prints.
#pragma once

#include <nlohmann/json.hpp>

#include "gestures/touch_frame.h"

namespace fandeck {

const char* to_string(ContactState s);
nlohmann::ordered_json to_json(const TouchFrame& f);

}  // namespace fandeck
