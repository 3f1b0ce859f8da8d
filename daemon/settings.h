// From the configuration file's settings to the stages' own parameters.
#pragma once

#include "daemon/config.h"
#include "daemon/table.h"

namespace fandeck {

// The fan's place and sizes on the screen, as the [fan] section sets them.
FanLayout layout_of(const FanSettings& fan);

// For an output of that many pixels (the display's, before rotation).
TableOptions table_options(const Config& config, int output_width, int output_height);

}  // namespace fandeck
