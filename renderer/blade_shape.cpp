#include "renderer/blade_shape.h"

#include <array>
#include <limits>

#include <glm/trigonometric.hpp>

#include "physics/maths.h"

namespace fandeck {

namespace {

// Keeps coordinates far inside int range whatever the snapshot says.
constexpr float kCoordLimit = 1.0e6f;

}  // namespace

std::optional<BladeShape> BladeShape::from(const BladeSnapshot& blade, float pivot_width_ratio) {
  if (!finite(blade.pivot) || !finite(blade.tip) || !finite(blade.width_px) ||
      !finite(blade.angle_deg) || !(blade.width_px > 0.5f))
    return std::nullopt;
  if (std::abs(blade.pivot.x) > kCoordLimit || std::abs(blade.pivot.y) > kCoordLimit ||
      std::abs(blade.tip.x) > kCoordLimit || std::abs(blade.tip.y) > kCoordLimit ||
      blade.width_px > kCoordLimit)
    return std::nullopt;

  BladeShape s;
  s.pivot_ = blade.pivot;
  const glm::vec2 d = blade.tip - blade.pivot;
  s.length_ = glm::length(d);
  if (s.length_ > 1e-3f) {
    s.axis_ = d / s.length_;
  } else {  // pivot and tip coincide: the angle is all we have
    const float a = glm::radians(blade.angle_deg);
    s.axis_ = {std::cos(a), std::sin(a)};
  }
  s.normal_ = {-s.axis_.y, s.axis_.x};

  const float half = blade.width_px / 2;
  s.radius_ = std::clamp(pivot_width_ratio, 0.02f, 1.0f) * half;
  s.inner_half_ = half - s.radius_;
  s.inner_len_ = std::max(s.length_ - s.radius_, 0.0f);
  const float side2 = s.inner_len_ * s.inner_len_ + s.inner_half_ * s.inner_half_;
  s.inv_side_len2_ = side2 > 0 ? 1.0f / side2 : 0.0f;
  return s;
}

PixelBox BladeShape::bounds(float grow, int w, int h) const {
  const float reach = radius_ + grow;
  const std::array<glm::vec2, 4> corners{
      pivot_ - axis_ * reach + normal_ * (inner_half_ + reach),
      pivot_ - axis_ * reach - normal_ * (inner_half_ + reach),
      pivot_ + axis_ * (inner_len_ + reach) + normal_ * (inner_half_ + reach),
      pivot_ + axis_ * (inner_len_ + reach) - normal_ * (inner_half_ + reach)};
  float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& c : corners) {
    x0 = std::min(x0, c.x), x1 = std::max(x1, c.x);
    y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
  }
  PixelBox b;
  b.x0 = static_cast<int>(std::floor(std::max(x0, 0.0f)));
  b.y0 = static_cast<int>(std::floor(std::max(y0, 0.0f)));
  b.x1 = static_cast<int>(std::ceil(std::min(x1, static_cast<float>(w - 1))));
  b.y1 = static_cast<int>(std::ceil(std::min(y1, static_cast<float>(h - 1))));
  return b;
}

Span BladeShape::core(int y, float depth, int w) const {
  Span s = planes_span(y, radius_ - depth, w);
  const float py = static_cast<float>(y) + 0.5f;
  while (s.x0 <= s.x1 && distance({s.x0 + 0.5f, py}) > -depth) ++s.x0;
  while (s.x1 >= s.x0 && distance({s.x1 + 0.5f, py}) > -depth) --s.x1;
  return s;
}

Span BladeShape::planes_span(int y, float reach, int w) const {
  // The triangle grown by reach lies inside six half-planes a.(p - pivot) <= c:
  // behind the pivot, beyond the tip, the two tapered sides, and the two tip
  // corners across the axis. For reach < 0 they bound the shrunk triangle.
  const float side_len = std::sqrt(inner_len_ * inner_len_ + inner_half_ * inner_half_);
  struct HalfPlane { glm::vec2 a; float c; };
  std::array<HalfPlane, 6> planes{
      HalfPlane{-axis_, reach}, HalfPlane{axis_, inner_len_ + reach},
      HalfPlane{-axis_ * inner_half_ + normal_ * inner_len_, reach * side_len},
      HalfPlane{-axis_ * inner_half_ - normal_ * inner_len_, reach * side_len},
      HalfPlane{normal_, inner_half_ + reach}, HalfPlane{-normal_, inner_half_ + reach}};
  float lo = 0.5f, hi = static_cast<float>(w) - 0.5f;  // pixel centres
  const float py = static_cast<float>(y) + 0.5f - pivot_.y;
  for (const auto& hp : planes) {
    // a.x * (x - pivot.x) + a.y * py <= c
    const float rhs = hp.c - hp.a.y * py;
    if (std::abs(hp.a.x) < 1e-9f) {
      if (rhs < 0) return {};
      continue;
    }
    const float bound = rhs / hp.a.x + pivot_.x;
    if (hp.a.x > 0) hi = std::min(hi, bound); else lo = std::max(lo, bound);
  }
  if (hi < lo) return {};
  Span s;
  s.x0 = static_cast<int>(std::ceil(lo - 0.5f));
  s.x1 = static_cast<int>(std::floor(hi - 0.5f));
  s.x0 = std::max(s.x0, 0);
  s.x1 = std::min(s.x1, w - 1);
  return s;
}

}  // namespace fandeck
