#include "gestures/recognizer_config.h"

#include <cmath>

namespace fandeck {

namespace {

void positive(std::vector<std::string>& errors, const char* name, double v) {
  if (!(std::isfinite(v) && v > 0)) errors.push_back(std::string(name) + " must be a number > 0");
}

void duration(std::vector<std::string>& errors, const char* name, std::int64_t v) {
  // an hour is far beyond any gesture; the limit keeps time arithmetic exact
  if (v < 0 || v > 3'600'000) errors.push_back(std::string(name) + " must be 0 to 3600000 ms");
}

}  // namespace

std::vector<std::string> check(const RecognizerConfig& c) {
  std::vector<std::string> e;
  positive(e, "touch_slop_mm", c.touch_slop_mm);
  positive(e, "double_tap_slop_mm", c.double_tap_slop_mm);
  duration(e, "double_tap_ms", c.double_tap_ms);
  duration(e, "double_tap_min_ms", c.double_tap_min_ms);
  if (c.double_tap_min_ms > c.double_tap_ms) e.push_back("double_tap_min_ms must not exceed double_tap_ms");
  duration(e, "long_press_ms", c.long_press_ms);
  duration(e, "tap_max_ms", c.tap_max_ms);
  duration(e, "hold2_ms", c.hold2_ms);
  positive(e, "min_flick_mm_s", c.min_flick_mm_s);
  positive(e, "max_flick_mm_s", c.max_flick_mm_s);
  if (c.min_flick_mm_s > c.max_flick_mm_s) e.push_back("min_flick_mm_s must not exceed max_flick_mm_s");
  const VelocityConfig& v = c.velocity;
  positive(e, "velocity.horizon_ms", v.horizon_ms);
  positive(e, "velocity.horizon_frames", v.horizon_frames);
  positive(e, "velocity.max_horizon_ms", v.max_horizon_ms);
  if (v.max_horizon_ms < v.horizon_ms) e.push_back("velocity.max_horizon_ms must not be below velocity.horizon_ms");
  positive(e, "velocity.stop_gap_ms", v.stop_gap_ms);
  positive(e, "velocity.stop_gap_frames", v.stop_gap_frames);
  positive(e, "velocity.up_gap_ms", v.up_gap_ms);
  positive(e, "velocity.up_gap_frames", v.up_gap_frames);
  positive(e, "velocity.rest_radius_mm", v.rest_radius_mm);
  positive(e, "velocity.rest_window_ms", v.rest_window_ms);
  positive(e, "velocity.rest_window_frames", v.rest_window_frames);
  positive(e, "velocity.max_interval_ms", v.max_interval_ms);
  positive(e, "velocity.quadratic_f_min", v.quadratic_f_min);
  if (v.min_samples < 2 || v.min_samples > 64) e.push_back("velocity.min_samples must be 2 to 64");
  if (v.quadratic_min_samples < 4 || v.quadratic_min_samples > 64)
    e.push_back("velocity.quadratic_min_samples must be 4 to 64");
  return e;
}

}  // namespace fandeck
