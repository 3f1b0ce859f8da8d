// DrawList: what a frame of the fan draws, in order, shared by the CPU
// rasteriser and the GPU compositor so both paint the same shapes.
//
// Order, bottom to top: the snapshot's draw order (FanSnapshot::order), or
// without one blades in catalogue order (blades[0] lowest) and the cover
// last; each blade's children (recursively) beneath it; then the pivot
// rivets. A shape wholly under a later one is marked hidden: it changes no
// visible pixel, but its shadow would darken the shape above.
#pragma once

#include <optional>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/fan_snapshot.h"
#include "renderer/blade_shape.h"
#include "renderer/style.h"

namespace fandeck {

struct DrawItem {
  const BladeSnapshot* blade = nullptr;
  BladeShape shape;
  bool cover = false;
  int depth = 0;
};

struct Rivet {
  glm::vec2 at;
  float radius;
};

class DrawList {
 public:
  // Rebuilds the list for `fan`; capacity is kept, so a steady frame allocates nothing.
  void build(const FanSnapshot& fan, const Style& style);
  const std::vector<DrawItem>& items() const { return visible_; }  // hidden ones left out
  const std::vector<Rivet>& rivets() const { return rivets_; }

 private:
  void flatten(const BladeSnapshot& b, const Style& style, int depth);
  std::vector<DrawItem> all_, visible_;
  std::vector<Rivet> rivets_;
};

}  // namespace fandeck
