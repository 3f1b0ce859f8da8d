#include "daemon/settings.h"

#include <algorithm>

namespace fandeck {

FanLayout layout_of(const FanSettings& f) {
  FanLayout l;
  l.pivot_x = f.pivot_x;
  l.pivot_y = f.pivot_y;
  l.blade_length = f.blade_length;
  l.blade_width = f.blade_width;
  l.sub_length = f.sub_blade_length;
  l.sub_width = f.sub_blade_width;
  l.blade_length_px = f.blade_length_px;
  l.blade_width_px = f.blade_width_px;
  l.sub_length_px = f.sub_blade_length_px;
  l.sub_width_px = f.sub_blade_width_px;
  return l;
}

TableOptions table_options(const Config& c, int output_width, int output_height) {
  TableOptions t;
  t.rotation = Rotation{c.display.rotation};
  // The fan is laid out on the upright screen.
  const int width = t.rotation.logical_width(output_width, output_height);
  const int height = t.rotation.logical_height(output_width, output_height);
  t.width = width;
  t.height = height;
  t.calibration = c.touch.calibration;
  t.catalogue = c.catalogue;

  RecognizerConfig& g = t.gestures;
  g.touch_slop_mm = c.gestures.touch_slop_mm;
  g.double_tap_slop_mm = c.gestures.double_tap_distance_mm;
  g.double_tap_ms = c.gestures.double_tap_interval_ms;
  g.long_press_ms = c.gestures.long_press_ms;
  g.min_flick_mm_s = c.gestures.flick_min_speed_mm_s;
  g.max_flick_mm_s = c.gestures.flick_max_speed_mm_s;

  const FanSettings& f = c.fan;
  FanParams& p = t.fan;
  t.layout = layout_of(f);
  t.layout->apply(p, width, height);
  p.lock_strength = static_cast<float>(f.lock_stiffness);
  p.reorient_strength = static_cast<float>(f.reorient_stiffness);
  p.grid_strength = static_cast<float>(f.grid_stiffness);
  p.grid_s = static_cast<float>(f.grid_arrival_ms) / 1000.0f;
  p.grid_gap = static_cast<float>(f.grid_spacing_px);
  p.open_deg = static_cast<float>(f.open_spacing_deg);
  p.world.step_hz = f.steps_per_second;
  p.world.iterations = f.relaxation_iterations;
  // Folded families keep their share of the sweeps (half, by default).
  const WorldConfig w0 = FanParams{}.world;
  p.world.light_iterations = std::max(1, w0.light_iterations * f.relaxation_iterations / w0.iterations);
  p.damping_per_s = static_cast<float>(f.damping);
  p.magic = f.magic;
  return t;
}

}  // namespace fandeck
