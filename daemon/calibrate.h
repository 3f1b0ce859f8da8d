// `fandeck calibrate`: five targets tapped in order give the touchscreen's
// calibration, a least-squares affine map from where the panel says it was
// touched to where the target was, in libinput's layout [a, b, c, d, e, f]
// (x' = a x + b y + c, y' = d x + e y + f, normalised coordinates) for
// LIBINPUT_CALIBRATION_MATRIX or `[touch] calibration`.
#pragma once

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "daemon/cli_input.h"
#include "gestures/touch_frame.h"

namespace fandeck {

// Where the targets are, normalised on the screen, in the order to tap.
inline constexpr std::array<glm::dvec2, 5> calibration_targets{
    {{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}, {0.1, 0.9}, {0.5, 0.5}}};

struct Calibration {
  std::array<double, 6> matrix{1, 0, 0, 0, 1, 0};
  double residual_mm = 0;  // root mean square distance of the fitted taps from their targets
};

// One tap per finger that went down and lifted: where it was, averaged over
// its life (normalised, as the panel reports it). Palms are left out.
std::vector<glm::dvec2> taps(const std::vector<TouchFrame>& frames);

// The least-squares fit of `touched[i]` onto `calibration_targets[i]`;
// nullopt when the taps cannot determine it (fewer than three apart).
// `surface` turns the residual into millimetres.
std::optional<Calibration> fit(const std::vector<glm::dvec2>& touched, SurfaceSize surface);

// {"matrix":[...],"residual_mm":...}
std::string to_json(const Calibration& c);
// ENV{LIBINPUT_CALIBRATION_MATRIX}="a b c d e f"
std::string udev_line(const Calibration& c);
// Puts the matrix into `path`'s [touch] calibration, keeping the rest of
// the file; the result must load, else the file is left as it was.
bool write_calibration(const std::string& path, const Calibration& c, std::string* error);

// `fandeck calibrate --replay FILE`: the fit from a recording of the five taps.
int calibrate_replay(const InputArgs& input, const std::string& write_path, std::ostream& out, std::ostream& err);

struct CalibrateOptions {
  std::string config_path;  // display and touch settings; empty: the installed file or defaults
  std::string write_path;   // where to write [touch] calibration; empty: print the udev line
  bool window = false;
};
// `fandeck calibrate`: the targets full screen, one after the other, live.
int calibrate_live(const CalibrateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace fandeck
