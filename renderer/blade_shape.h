// BladeShape: a blade's outline as an exact signed distance field.
//
// The outline is a thin triangle (apex at the pivot, base across the tip)
// dilated by a radius r: a round end of radius r around the pivot, straight
// tapered sides, and a flat tip with corners rounded by r. Its width is 2r at
// the pivot and exactly width_px at the tip. One exact distance gives the
// antialiased edge, the outline band and the soft shadow.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "physics/fan_snapshot.h"
#include "renderer/canvas.h"

namespace fandeck {

class BladeShape {
 public:
  // nullopt for a blade that cannot be drawn (non-finite, no width).
  static std::optional<BladeShape> from(const BladeSnapshot& blade, float pivot_width_ratio);

  // Signed distance (px) from world point p to the outline; negative inside.
  float distance(glm::vec2 p) const {
    const glm::vec2 d = p - pivot_;
    const float u = glm::dot(d, axis_);
    const float v = std::abs(glm::dot(d, normal_));  // folded: the shape is symmetric
    // Squared distance to the inner triangle's slanted half-edge (pivot to a
    // base corner) and to its half-base (the flat tip), one square root.
    const float t = std::clamp((u * inner_len_ + v * inner_half_) * inv_side_len2_, 0.0f, 1.0f);
    const float sx = u - t * inner_len_, sy = v - t * inner_half_;
    const float bx = u - inner_len_, by = v - std::clamp(v, 0.0f, inner_half_);
    float dist = std::sqrt(std::min(sx * sx + sy * sy, bx * bx + by * by));
    const bool inside = u >= 0 && u <= inner_len_ && v * inner_len_ <= inner_half_ * u;
    if (inside) dist = -dist;
    return dist - radius_;
  }

  // Pixel rows/columns that can lie within `grow` px of the outline, clipped to w x h.
  PixelBox bounds(float grow, int w, int h) const;
  // Pixels of row y whose centres can lie within `grow` px of the outline.
  Span span(int y, float grow, int w) const { return planes_span(y, radius_ + grow, w); }
  // Pixels of row y at least `depth` px inside the outline (distance <= -depth).
  // Exact: the distance is convex along a row, so checking the ends suffices.
  Span core(int y, float depth, int w) const;

  glm::vec2 pivot() const { return pivot_; }
  glm::vec2 axis() const { return axis_; }      // unit, pivot -> tip
  glm::vec2 normal() const { return normal_; }  // unit, axis turned +90 deg on screen
  float length() const { return length_; }      // pivot to tip
  float radius() const { return radius_; }
  float tip_width() const { return 2 * (inner_half_ + radius_); }
  // Full width of the blade at distance u from the pivot along the axis.
  float width_at(float u) const {
    if (inner_len_ <= 0) return 2 * radius_;
    return 2 * (radius_ + inner_half_ * std::clamp(u / inner_len_, 0.0f, 1.0f));
  }

  // True when `inner` lies wholly at least `margin` px inside this shape. The
  // distance is convex and 1-Lipschitz, so testing inner's triangle corners
  // against depth margin + inner's radius is exact enough and never wrong.
  bool covers(const BladeShape& inner, float margin) const {
    const glm::vec2 base = inner.pivot_ + inner.axis_ * inner.inner_len_;
    const glm::vec2 side = inner.normal_ * inner.inner_half_;
    const float limit = -(margin + inner.radius_);
    return distance(inner.pivot_) <= limit && distance(base + side) <= limit && distance(base - side) <= limit;
  }

  // The same shape moved by `by` (shadows).
  BladeShape moved(glm::vec2 by) const {
    BladeShape s = *this;
    s.pivot_ += by;
    return s;
  }

 private:
  // Row y against the inner triangle's half-planes pushed out by `reach`
  // (inward when negative); covers every pixel within reach of the triangle.
  Span planes_span(int y, float reach, int w) const;

  glm::vec2 pivot_{0, 0};
  glm::vec2 axis_{1, 0};
  glm::vec2 normal_{0, 1};
  float length_ = 0;
  float radius_ = 0;
  float inner_len_ = 0;   // triangle apex (pivot) to base, along the axis
  float inner_half_ = 0;  // triangle base half-height
  float inv_side_len2_ = 0;  // 1 / |(inner_len, inner_half)|^2, 0 when degenerate
};

}  // namespace fandeck
