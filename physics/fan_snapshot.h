// FanSnapshot: the read-only view of the fan deck that the renderer draws and
// `--dump-state` / the control socket print. World units are screen pixels,
// x right and y down, so the renderer and JSON need no transform.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/maths.h"

namespace fandeck {

struct BladeSnapshot {
  int id = 0;                 // stable id (catalogue order); cover is -1
  std::string label;          // UTF-8
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
  glm::vec2 pivot{0, 0};      // where the blade hinges (px)
  glm::vec2 tip{0, 0};        // the far end's centre (px)
  float angle_deg = 0;        // direction pivot->tip, degrees, 0 = +x, clockwise on screen (y down)
  float width_px = 0;         // blade width at the tip (it tapers toward the pivot)
  bool attached = true;       // hinged on its ring (false once detached)
  bool expanded = false;      // sub-blades bloomed
  std::vector<BladeSnapshot> children;  // sub-category blades
};

struct FanSnapshot {
  double t_ms = 0;            // simulated time
  float open = 0;             // open state in [0, 1]
  bool locked = false;
  bool grid = false;
  BladeSnapshot cover;
  std::vector<BladeSnapshot> blades;  // category blades, catalogue order
  // Draw order, bottom to top: blade indices, -1 the cover (empty: blades in
  // catalogue order, then the cover). A bloomed family lies above its
  // neighbours, a loose blade above everything.
  std::vector<int> order;
  std::vector<BladeSnapshot> leaving;  // removed by a reload, flying off screen (drawn on top)
};

// Every number of the blade and its sub-blades is finite.
inline bool finite(const BladeSnapshot& b) {
  if (!finite(b.pivot) || !finite(b.tip) || !finite(b.angle_deg) || !finite(b.width_px)) return false;
  for (const BladeSnapshot& c : b.children)
    if (!finite(c)) return false;
  return true;
}

// Every number of the fan is finite.
inline bool finite(const FanSnapshot& s) {
  if (!finite(s.open) || !finite(s.cover)) return false;
  for (const BladeSnapshot& b : s.blades)
    if (!finite(b)) return false;
  for (const BladeSnapshot& b : s.leaving)
    if (!finite(b)) return false;
  return true;
}

}  // namespace fandeck
