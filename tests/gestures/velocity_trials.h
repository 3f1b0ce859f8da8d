// Flick trials with exact ground truth: a finger eases into a known
// velocity, a simulated panel samples it, the recogniser reports the flick.
// Shared by the velocity tests (which assert the error bounds) and
// bench-gestures-velocity (which prints the figures).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gestures/recognizer.h"
#include "tests/gestures/synthetic_touch.h"

namespace fandeck::synthetic {

struct FlickTrial {
  double rate_hz = 100;
  double jitter = 0;
  double noise_mm = 0.3;
  double release_delay_ms = 0;
  double speed_mm_s = 800;
  double direction_deg = 0;
  std::uint32_t seed = 1;
  // The finger eases into its speed over ramp_ms, then keeps it for hold_ms
  // and lifts. hold_ms = 0: still accelerating at the release.
  double ramp_ms = 60, hold_ms = 240;
};

struct FlickResult {
  bool flicked = false;      // a flick was reported
  double speed_error = 1;    // |estimated speed / true speed - 1|
  double direction_error_deg = 180;
  double speed_mm_s = 0;
};

inline FlickResult run_flick(const FlickTrial& trial, const RecognizerConfig& config = {}) {
  const double a = trial.direction_deg * std::numbers::pi / 180.0;
  const Point v{trial.speed_mm_s * std::cos(a), trial.speed_mm_s * std::sin(a)};
  Finger f;
  f.id = 7;
  f.t_down_ms = 1000;
  f.t_lift_ms = 1000 + trial.ramp_ms + trial.hold_ms;
  f.release_delay_ms = trial.release_delay_ms;
  // Centre of the table, so the path stays on it at any speed and angle.
  const double travel_s = (trial.ramp_ms / 2 + trial.hold_ms) / 1000.0;
  f.path = flick({609 - v.x * travel_s / 2, 342 - v.y * travel_s / 2}, v, trial.ramp_ms / 1000.0);
  Panel panel{trial.rate_hz, trial.jitter, trial.noise_mm, trial.seed, table};
  Recognizer recognizer(config);
  FlickResult result;
  for (const TouchFrame& frame : render({f}, panel)) {
    for (const Gesture& g : recognizer.feed(frame)) {
      if (g.type != GestureType::flick) continue;
      result.flicked = true;
      result.speed_mm_s = std::hypot(g.vx_mm_s, g.vy_mm_s);
      result.speed_error = std::fabs(result.speed_mm_s / trial.speed_mm_s - 1);
      const double diff = std::atan2(g.vy_mm_s, g.vx_mm_s) - a;
      result.direction_error_deg = std::fabs(std::remainder(diff, 2 * std::numbers::pi)) * 180 / std::numbers::pi;
    }
  }
  return result;
}

struct FlickFigures {
  int trials = 0, missed = 0;
  double max_speed_error = 0, rms_speed_error = 0, max_direction_error_deg = 0, rms_direction_error_deg = 0;
};

// Every combination of the given rates, jitters and delays, over speeds
// 300-2000 mm/s, 12 directions and `seeds` noise draws.
inline FlickFigures flick_figures(const std::vector<double>& rates, const std::vector<double>& jitters,
                                  const std::vector<double>& delays, int seeds, double noise_mm = 0.3,
                                  const RecognizerConfig& config = {}, double ramp_ms = 60, double hold_ms = 240) {
  FlickFigures fig;
  double se2 = 0, de2 = 0;
  std::uint32_t seed = 1;
  for (double rate : rates)
    for (double jitter : jitters)
      for (double delay : delays)
        for (double speed : {300.0, 800.0, 2000.0})
          for (int dir = 0; dir < 12; ++dir)
            for (int s = 0; s < seeds; ++s) {
              const FlickResult r =
                  run_flick({rate, jitter, noise_mm, delay, speed, dir * 30.0 + 7.0, seed++, ramp_ms, hold_ms}, config);
              ++fig.trials;
              if (!r.flicked) {
                ++fig.missed;
                continue;
              }
              fig.max_speed_error = std::max(fig.max_speed_error, r.speed_error);
              fig.max_direction_error_deg = std::max(fig.max_direction_error_deg, r.direction_error_deg);
              se2 += r.speed_error * r.speed_error;
              de2 += r.direction_error_deg * r.direction_error_deg;
            }
  const int n = std::max(1, fig.trials - fig.missed);
  fig.rms_speed_error = std::sqrt(se2 / n);
  fig.rms_direction_error_deg = std::sqrt(de2 / n);
  return fig;
}

}  // namespace fandeck::synthetic
