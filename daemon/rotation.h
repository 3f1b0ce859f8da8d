// Rotation: a panel mounted turned. The picture is turned `degrees`
// clockwise on the panel, so the viewer sees it upright; the fan lives on
// the upright ("logical") screen, whose size swaps for 90 and 270.
//
//   panel (as the output and the touchscreen report it)  <->  logical screen
//
// Touches arrive in the panel's normalised space (after its calibration)
// and are turned onto the logical screen (to_logical); what is drawn is
// turned back onto the output (on_output). Both are exact for these four
// angles, so a rotated replay gives the fan state of an unrotated replay of
// touches turned by hand.
#pragma once

#include <array>

#include "physics/fan_snapshot.h"
#include "renderer/overlay.h"
#include "renderer/style.h"

namespace fandeck {

struct Rotation {
  int degrees = 0;  // 0, 90, 180, 270

  bool swaps() const { return degrees == 90 || degrees == 270; }
  // The logical screen for an output of w x h pixels.
  int logical_width(int w, int h) const { return swaps() ? h : w; }
  int logical_height(int w, int h) const { return swaps() ? w : h; }
  // Panel-normalised -> logical-normalised, in libinput's layout
  // [a b c; d e f]: x' = a x + b y + c, y' = d x + e y + f.
  std::array<double, 6> to_logical() const;
  // A logical pixel position on the output of w x h pixels.
  glm::vec2 on_output(glm::vec2 logical_px, int w, int h) const;
};

// The snapshot and overlay as drawn on the output of w x h pixels.
FanSnapshot on_output(const FanSnapshot& logical, Rotation r, int w, int h);
Overlay on_output(const Overlay& logical, Rotation r, int w, int h);

// The upright style as seen on the turned output: shadows fall down and
// labels read left to right for the viewer.
Style on_output(const Style& upright, Rotation r);

// m1 after m0, both in libinput's layout.
std::array<double, 6> compose(const std::array<double, 6>& m1, const std::array<double, 6>& m0);

}  // namespace fandeck
