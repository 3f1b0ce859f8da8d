// The outputs (monitors) a table can be shown on, and which one a
// [[table]] output names: an SDL display index, the name SDL gives the
// display (SDL_GetDisplayName: X11 and Wayland give the monitor's or the
// output's name), or, on KMSDRM, whose displays SDL numbers without names,
// the DRM connector ("HDMI-A-1"), read through libdrm in the order SDL
// adds them (the connected connectors of the first card that has one).
#pragma once

#include <string>
#include <vector>

#include "daemon/config.h"

namespace fandeck {

struct Output {
  int index = 0;          // SDL's display index
  std::string name;       // SDL_GetDisplayName
  std::string connector;  // KMSDRM: the DRM connector; "" elsewhere
  int width = 0, height = 0;
};

// SDL's displays now (SDL's video subsystem must be initialised).
std::vector<Output> list_outputs();
// The display index a table's output names, or -1 with the reason.
int find_output(const TableSettings& table, const std::vector<Output>& outputs, std::string* why);
// For the log: `0 "HDMI-A-1" 1920x1080, 1 ...`.
std::string describe(const std::vector<Output>& outputs);

}  // namespace fandeck
