// The fan snapshot as JSON (`replay --dump-state`, the control socket's
// `state`): screen pixels, y down, angles in degrees.
#pragma once

#include <nlohmann/json.hpp>

#include "physics/fan_snapshot.h"

namespace fandeck {

nlohmann::ordered_json to_json(const FanSnapshot& s);

}  // namespace fandeck
