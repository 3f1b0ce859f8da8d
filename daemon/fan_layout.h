// FanLayout: where the fan hinges and how big its blades are, as fractions
// of the screen, so the default fan fits and looks the same from 1280x720 to
// 3840x2160 and on a portrait panel. A size given in pixels wins over its
// fraction (a kiosk that wants exact pixels).
#pragma once

#include "physics/fan.h"

namespace fandeck {

struct FanLayout {
  double pivot_x = 0.5, pivot_y = 0.85;  // the ring: fractions of the screen's width and height
  // Fractions of the screen's shorter side (its height in landscape, its
  // width in portrait): the fan's reach is bounded by the room above the
  // ring and either side of it, which both scale with the shorter side.
  // The blade's length is the kiosk's choice; the other sizes keep the
  // fan's own proportions (physics/fan.h owns the blade's shape).
  double blade_length = 0.39;
  double blade_width = blade_length * proportion(&FanParams::blade_width);
  double sub_length = blade_length * proportion(&FanParams::sub_length);
  double sub_width = blade_length * proportion(&FanParams::sub_width);
  // Pixels; 0 = from the fraction above.
  double blade_length_px = 0, blade_width_px = 0;
  double sub_length_px = 0, sub_width_px = 0;

  static double proportion(float FanParams::*size) {
    const FanParams p;
    return static_cast<double>(p.*size) / static_cast<double>(p.blade_length);
  }
  // The ring and the sizes of `p` for a width x height screen.
  void apply(FanParams& p, int width, int height) const;
};

}  // namespace fandeck
