// Visibility: which parts of a layer a frame can see. Each shape is a convex
// polygon; what later opaque shapes cover exactly (their bodies at least a
// pixel inside the edge) is cut away, so the GPU shades each covered pixel
// once instead of once per layer (fill rate is what a software GL such as
// llvmpipe runs out of). Pieces stay convex: P minus convex Q is at most one
// piece per edge of Q.
#pragma once

#include <array>
#include <vector>

#include <glm/vec2.hpp>

#include "renderer/blade_shape.h"

namespace fandeck {

struct Convex {
  static constexpr int kMax = 16;
  std::array<glm::vec2, kMax> v;
  int n = 0;
  glm::vec2 lo{0, 0}, hi{0, 0};  // bounding box, kept by finish()
  bool empty() const { return n < 3; }
  void finish();
  float area() const;
  float perimeter() const;
};

// What drawing a piece costs a rasteriser that shades in small blocks
// (llvmpipe: 4x4 pixels, 64-pixel tiles): its pixels, its edges (along which
// blocks are only partly covered but shaded whole, and edges are set up and
// binned), and each triangle's setup. A cut that hides a few pixels but
// leaves slivers costs more than it saves.
struct ShadeCost {
  float per_px = 0, per_edge_px = 0, per_triangle = 0;  // any one unit (ns here)
  float of(const Convex& c) const {
    return c.empty() ? 0 : per_px * c.area() + per_edge_px * c.perimeter() + per_triangle * (c.n - 2);
  }
};

// Every pixel within `reach` of the inner triangle (reach = radius: the shape
// itself; more for its edge or shadow), moved by `by`.
Convex outer_polygon(const BladeShape& s, float reach, glm::vec2 by = {0, 0});
// Wholly inside the shape, at least `depth` px inside its edge; empty when the
// shape is thinner than that.
Convex inner_polygon(const BladeShape& s, float depth);

// The axis-aligned box lo..hi.
Convex box_polygon(glm::vec2 lo, glm::vec2 hi);

// The part of `p` inside the axis-aligned box lo..hi.
Convex clip_box(const Convex& p, glm::vec2 lo, glm::vec2 hi);

// Cuts `q` out of every piece (pieces wholly inside it go). `scratch` is
// reused; `limit` caps the pieces (beyond it a piece is kept whole: drawing
// too much is only slower), and so does `cost` where given: a piece is cut
// only where what is left of it costs less to draw than it does whole.
void subtract(std::vector<Convex>& pieces, const Convex& q, std::vector<Convex>& scratch, std::size_t limit = 64,
              const ShadeCost* cost = nullptr);

}  // namespace fandeck
