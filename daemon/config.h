// Config: everything /etc/fandeck/fandeck.toml can set, with built-in
// defaults. daemon/fandeck.toml documents every key; its values are the
// defaults below, and a test keeps the two equal.
//
// A user's mistake in the file is reported as `path:line: reason` and never
// replaces a configuration that was good before (see LiveConfig).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/fan_layout.h"
#include "gestures/recognizer_config.h"
#include "physics/catalogue.h"
#include "physics/fan.h"

namespace fandeck {

// The catalogue (categories, sub-categories, labels, colours) is the fan's
// own type: physics/catalogue.h. The loader fills it.

// The fan's design-time parameters, as plain numbers. The daemon maps them
// onto the physics model's own parameter struct. Sizes are fractions of the
// screen (or pixels, the fan's world unit, where a `_px` key overrides one),
// stiffnesses are the paper's sliders in [0, 1].
// A float default as the decimal a config file writes (0.85f is not 0.85).
inline double decimal(double v) { return std::round(v * 1e6) / 1e6; }

struct FanSettings {
  // Layout on the screen: the kiosk's choice. Fractions of the screen, so the
  // fan looks the same on any size (daemon/fan_layout.h); a size in pixels,
  // when set (> 0), overrides its fraction.
  double pivot_x = FanLayout{}.pivot_x;  // fan pivot, fraction of screen width
  double pivot_y = FanLayout{}.pivot_y;  // fan pivot, fraction of screen height
  double blade_length = decimal(FanLayout{}.blade_length);  // fractions of the shorter side
  double blade_width = decimal(FanLayout{}.blade_width);
  double sub_blade_length = decimal(FanLayout{}.sub_length);
  double sub_blade_width = decimal(FanLayout{}.sub_width);
  double blade_length_px = 0;  // 0: from the fraction
  double blade_width_px = 0;
  double sub_blade_length_px = 0;
  double sub_blade_width_px = 0;
  // Feel: the fan's own defaults (physics/fan.h), tuned by its scenario tests.
  double open_spacing_deg = decimal(FanParams{}.open_deg);  // between neighbours, fan open
  double lock_stiffness = decimal(FanParams{}.lock_strength);
  double reorient_stiffness = decimal(FanParams{}.reorient_strength);
  double grid_stiffness = decimal(FanParams{}.grid_strength);
  int grid_arrival_ms = static_cast<int>(FanParams{}.grid_s * 1000 + 0.5f);
  double grid_spacing_px = decimal(FanParams{}.grid_gap);
  int steps_per_second = FanParams{}.world.step_hz;
  int relaxation_iterations = FanParams{}.world.iterations;
  double damping = decimal(FanParams{}.damping_per_s);      // per second: v decays as e^(-damping t)
  bool magic = FanParams{}.magic;                  // false: scene 0, natural constraints only
  bool operator==(const FanSettings&) const = default;
};

// Gesture recognition thresholds (millimetres on the panel, milliseconds).
struct GestureSettings {
  // Defaults are the recogniser's own (justified in gestures/recognizer_config.h).
  double touch_slop_mm = RecognizerConfig{}.touch_slop_mm;
  double double_tap_distance_mm = RecognizerConfig{}.double_tap_slop_mm;
  int double_tap_interval_ms = static_cast<int>(RecognizerConfig{}.double_tap_ms);
  int long_press_ms = static_cast<int>(RecognizerConfig{}.long_press_ms);
  double flick_min_speed_mm_s = RecognizerConfig{}.min_flick_mm_s;
  double flick_max_speed_mm_s = RecognizerConfig{}.max_flick_mm_s;
  bool operator==(const GestureSettings&) const = default;
};

struct DisplaySettings {
  int width = 1280;         // window / offscreen size; full screen uses the mode
  int height = 800;
  bool fullscreen = true;
  std::string driver;       // SDL video driver; empty lets SDL choose
  bool vsync = true;
  bool debug_overlay = false;
  std::string renderer = "auto";  // "gpu", "cpu" or "auto" (GPU if it starts, else CPU)
  // Degrees clockwise the picture is turned on the panel (0, 90, 180, 270):
  // a panel mounted turned shows the fan upright, touches follow.
  int rotation = 0;
  bool operator==(const DisplaySettings&) const = default;
};

enum class TouchBackend { libinput, libevdev };

struct TouchSettings {
  TouchBackend backend = TouchBackend::libinput;
  std::string seat = "seat0";   // libinput udev seat
  std::string device;           // libevdev: device node (required there)
  std::string name_match;       // pick the first touchscreen whose name contains this
  // libinput's calibration layout [a b c; d e f]: x' = a x + b y + c, y' = d x + e y + f,
  // in normalised coordinates. Identity = use touches as the panel reports them.
  std::array<double, 6> calibration{1, 0, 0, 0, 1, 0};
  bool operator==(const TouchSettings&) const = default;
};

struct ControlSettings {
  std::string socket = "/run/fandeck/control";
  bool operator==(const ControlSettings&) const = default;
};

// The kiosk's unattended behaviour and fleet reporting.
struct KioskSettings {
  double attract_after_s = 0;      // no touch for this long: the attract loop plays (0: never)
  std::string attract_recording;   // the loop; empty: the bundled tour
  double blank_after_s = 0;        // no touch for this long: the screen goes black (0: never)
  std::string metrics_file;        // Prometheus textfile, rewritten every 15 s; empty: none
  bool operator==(const KioskSettings&) const = default;
};

// TUIO 1.1 out (OSC over UDP): off unless a target is set.
struct TuioSettings {
  std::string target;  // "host:port"; empty: no TUIO
  bool operator==(const TuioSettings&) const = default;
};

// One [[table]] section: a screen with its own fan, drawn on one output and
// touched through one touchscreen (config_tables.cpp reads it). Absent
// settings fall back to the file's [display], [touch] and [catalogue].
struct TableSettings {
  std::string output;          // SDL display name or DRM connector ("HDMI-A-1"); empty: by index
  int output_index = 0;        // SDL display index, when `output` is empty
  // The touchscreen: every criterion given must hold ("" = any).
  std::string name_match;      // its name contains this
  std::string device;          // its node (symlinks such as /dev/input/by-path/... resolved)
  std::string id_path;         // its udev ID_PATH (the port it is plugged into)
  std::optional<int> rotation;                     // else [display] rotation
  std::optional<std::array<double, 6>> calibration;  // else [touch] calibration
  std::optional<Catalogue> catalogue;              // else [catalogue]
  bool operator==(const TableSettings&) const = default;
};

struct Config {
  Catalogue catalogue;
  FanSettings fan;
  GestureSettings gestures;
  DisplaySettings display;
  TouchSettings touch;
  ControlSettings control;
  KioskSettings kiosk;
  TuioSettings tuio;
  std::vector<TableSettings> tables;  // [[table]]; none: one table on display 0, every touchscreen
  bool operator==(const Config&) const = default;
};

// The built-in configuration, demo catalogue of paint colours included.
Config default_config();

// Where the installed configuration lives: <sysconfdir>/fandeck/fandeck.toml
// (/etc/fandeck/fandeck.toml for a /usr install).
const char* default_config_path();

// A parsed configuration, or why not: `path:line: reason` (`path: reason`
// when no line applies, e.g. an unreadable file).
struct ConfigLoad {
  std::optional<Config> config;
  std::string error;
  explicit operator bool() const { return config.has_value(); }
};

// Keys absent from the file keep their default; unknown keys are errors.
ConfigLoad load_config(const std::string& path);
ConfigLoad parse_config(std::string_view text, const std::string& source_name);

// `path`, else the installed file (default_config_path()) if it exists, else
// "" (the built-in defaults): which file a command reads when none is named.
std::string config_path_or_default(const std::string& path);
// The configuration a command runs with: that file, or the built-in defaults
// when there is none. A file that does not load: its error on `err`, nullopt.
std::optional<Config> load_config_or_default(const std::string& path, std::ostream& err);

// The running configuration. reload() re-reads the file and swaps it in only
// if it is valid; otherwise the old configuration stays and the error says why.
class LiveConfig {
 public:
  LiveConfig(std::string path, Config initial);
  const Config& current() const { return current_; }
  const std::string& path() const { return path_; }

  struct Outcome {
    bool applied = false;
    std::string error;  // set when not applied
  };
  Outcome reload();

 private:
  std::string path_;
  Config current_;
};

// `fandeck config check FILE`: prints `FILE: ok` and returns 0, or the error
// and returns 1.
int config_check_command(const std::string& path, std::ostream& out, std::ostream& err);

}  // namespace fandeck
