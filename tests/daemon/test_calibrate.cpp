// `fandeck calibrate`: a synthetic recording of the five taps on a panel
// under a known affine distortion gives back the matrix that undoes it.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "daemon/calibrate.h"
#include "daemon/config.h"
#include "tests/tools/touch_panel.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;

namespace {

using Affine = std::array<double, 6>;

glm::dvec2 apply(const Affine& m, glm::dvec2 p) {
  return {m[0] * p.x + m[1] * p.y + m[2], m[3] * p.x + m[4] * p.y + m[5]};
}

Affine inverse(const Affine& m) {
  const double det = m[0] * m[4] - m[1] * m[3];
  const double a = m[4] / det, b = -m[1] / det, d = -m[3] / det, e = m[0] / det;
  return {a, b, -(a * m[2] + b * m[5]), d, e, -(d * m[2] + e * m[5])};
}

// The panel says it was touched at distortion(target) for each target, in
// order, each tap three frames long; `units` per axis, 10 units per mm.
std::string recording(const Affine& distortion, std::size_t count, const std::string& path) {
  const int w = 16000, h = 9000;
  fandeck::test::TouchPanel panel(w, h, 10);
  std::int64_t t = 100'000;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec2 n = apply(distortion, calibration_targets[i]);
    const glm::vec2 at{float(n.x * (w - 1)), float(n.y * (h - 1))};
    for (int k = 0; k < 3; ++k) panel.frame(t += 12'000, {{int(i) + 1, at}});
    panel.frame(t += 12'000, {});
    t += 700'000;
  }
  std::ofstream out(path);
  write_libinput_record(panel.recording(), out);
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("fandeck calibrate --replay recovers a known affine distortion within 0.5 %") {
  const Affine distortion{0.93, 0.04, 0.03, -0.03, 0.88, 0.07};  // squeezed, sheared, shifted
  const Affine want = inverse(distortion);
  const std::string base = "/tmp/fandeck-calibrate-" + std::to_string(::getpid());
  const std::string rec = recording(distortion, 5, base + ".yml");
  auto r = run(std::string(FANDECK_BIN) + " calibrate --replay " + rec);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["matrix"].size() == 6);
  double largest = 0;
  for (double v : want) largest = std::max(largest, std::abs(v));
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("entry " << i);
    CHECK(std::abs(j["matrix"][i].get<double>() - want[i]) <= 0.005 * largest);
  }
  CHECK(j["residual_mm"].get<double>() < 0.1);  // an exact affine fits to the panel's rounding

  SECTION("--write puts it into [touch] calibration, keeping the rest of the file") {
    const std::string cfg = base + ".toml";
    std::ofstream(cfg) << "# my kiosk\n[display]\nwidth = 800\n\n[touch]\nseat = \"seat1\"\ncalibration = [1, 0, 0, 0, 1, 0]\n";
    REQUIRE(run(std::string(FANDECK_BIN) + " calibrate --replay " + rec + " --write " + cfg).status == 0);
    const ConfigLoad loaded = load_config(cfg);
    REQUIRE(loaded);
    CHECK(loaded.config->touch.seat == "seat1");
    CHECK(loaded.config->display.width == 800);
    for (std::size_t i = 0; i < 6; ++i) CHECK(loaded.config->touch.calibration[i] == Approx(want[i]).margin(0.005));
    CHECK_THAT(slurp(cfg), Catch::StartsWith("# my kiosk\n"));
    std::remove(cfg.c_str());
  }
  std::remove(rec.c_str());
}

TEST_CASE("the calibration fit: the residual is the taps' distance from their targets in millimetres") {
  std::vector<glm::dvec2> touched(calibration_targets.begin(), calibration_targets.end());
  touched[4] += glm::dvec2{0.01, 0};  // the centre tap 1 % of the width to the right
  const auto c = fit(touched, {500, 300});
  REQUIRE(c);
  // Least squares spreads the 5 mm miss; what is left is under it, not zero.
  CHECK(c->residual_mm > 0.5);
  CHECK(c->residual_mm < 5);
  CHECK(udev_line(*c).rfind("ENV{LIBINPUT_CALIBRATION_MATRIX}=\"", 0) == 0);
  CHECK_FALSE(fit({{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}}, {500, 300}));
}

TEST_CASE("fandeck calibrate --replay with too few taps says so") {
  const std::string rec = recording({1, 0, 0, 0, 1, 0}, 3, "/tmp/fandeck-calibrate-3-" + std::to_string(::getpid()) + ".yml");
  auto r = run(std::string(FANDECK_BIN) + " calibrate --replay " + rec);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains(": 3 taps; calibration needs 5"));
  std::remove(rec.c_str());
}
