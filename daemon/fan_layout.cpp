#include "daemon/fan_layout.h"

#include <algorithm>

namespace fandeck {

void FanLayout::apply(FanParams& p, int width, int height) const {
  const double shorter = std::max(1, std::min(width, height));
  auto size = [shorter](double px, double fraction) { return static_cast<float>(px > 0 ? px : fraction * shorter); };
  p.ring = {static_cast<float>(pivot_x * width), static_cast<float>(pivot_y * height)};
  p.blade_length = size(blade_length_px, blade_length);
  p.blade_width = size(blade_width_px, blade_width);
  p.sub_length = size(sub_length_px, sub_length);
  p.sub_width = size(sub_width_px, sub_width);
}

}  // namespace fandeck
