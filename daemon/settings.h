// From the configuration file's settings to the stages' own parameters.
#pragma once

#include "daemon/config.h"
#include "daemon/table.h"

namespace fandeck {

// For an output of that many pixels (the display's, before rotation).
TableOptions table_options(const Config& config, int output_width, int output_height);

}  // namespace fandeck
