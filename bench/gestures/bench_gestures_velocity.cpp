// bench-gestures-velocity: the velocity estimator's error on synthetic
// flicks with exact ground truth (0.3 mm noise, 38-250 Hz, regular and
// jittered report times, prompt and delayed releases). Prints one JSON
// object: per rate and overall (finger at constant speed at the release), max and RMS speed error (fraction) and
// direction error (degrees), and the number of flicks not reported.
#include <cstdio>
#include <string>

#include "tests/gestures/velocity_trials.h"

using namespace fandeck;
using namespace fandeck::synthetic;

namespace {

void print(const char* name, const FlickFigures& f, bool last) {
  std::printf("  \"%s\": {\"trials\": %d, \"missed\": %d, \"max_speed_error\": %.4f, \"rms_speed_error\": %.4f, "
              "\"max_direction_error_deg\": %.3f, \"rms_direction_error_deg\": %.3f}%s\n",
              name, f.trials, f.missed, f.max_speed_error, f.rms_speed_error, f.max_direction_error_deg,
              f.rms_direction_error_deg, last ? "" : ",");
}

}  // namespace

int main(int argc, char** argv) {
  RecognizerConfig config;
  // To compare the fits: bench-gestures-velocity [linear|quadratic|adaptive]
  const std::string fit = argc > 1 ? argv[1] : "adaptive";
  using Fit = VelocityConfig::Fit;
  config.velocity.fit = fit == "linear" ? Fit::linear : fit == "quadratic" ? Fit::quadratic : Fit::adaptive;
  const std::vector<double> jitters{0.0, 0.35};
  const std::vector<double> delays{0.0, 40.0};
  std::printf("{\n  \"fit\": \"%s\",\n", fit.c_str());
  for (double rate : {38.0, 60.0, 90.0, 125.0, 250.0}) {
    const std::string name = "rate_" + std::to_string(static_cast<int>(rate)) + "hz";
    print(name.c_str(), flick_figures({rate}, jitters, delays, 4, 0.3, config), false);
  }
  print("all", flick_figures({38, 60, 90, 125, 250}, jitters, delays, 4, 0.3, config), false);
  // Not part of the bounds: a finger still accelerating (0 to v in 150 ms)
  // at the release, where a linear fit lags and a quadratic one follows.
  for (double rate : {38.0, 60.0, 90.0, 125.0, 250.0}) {
    const std::string name = "accelerating_rate_" + std::to_string(static_cast<int>(rate)) + "hz";
    print(name.c_str(), flick_figures({rate}, jitters, delays, 4, 0.3, config, 150, 0), false);
  }
  print("accelerating_all", flick_figures({38, 60, 90, 125, 250}, jitters, delays, 4, 0.3, config, 150, 0), true);
  std::printf("}\n");
}
