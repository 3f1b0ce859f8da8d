// From the configuration file's settings to the stages' own parameters.
#pragma once

#include "daemon/config.h"
#include "daemon/table.h"

namespace fandeck {

TableOptions table_options(const Config& config, int width, int height);

}  // namespace fandeck
