// Metrics: what a fleet of tables reports, in the Prometheus text
// exposition format (through prometheus-cpp's registry and serialiser).
//
//   fandeck_touches_total, fandeck_gestures_total{type}, fandeck_frames_presented_total,
//   fandeck_frame_seconds (histogram: drawing and presenting one frame),
//   fandeck_input_to_present_seconds (histogram: a touch's kernel stamp to
//   the present that shows it), fandeck_touchscreens_{added,removed}_total,
//   fandeck_config_reloads_total{result}, fandeck_errors_total{kind},
//   fandeck_uptime_seconds, fandeck_build_info{version}
//
// `fandeck ctl metrics` prints it; `[kiosk] metrics_file` is rewritten with
// it atomically (node_exporter's textfile collector).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "gestures/gesture.h"

namespace fandeck {

class Metrics {
 public:
  explicit Metrics(std::int64_t start_us);
  ~Metrics();

  void touch_down();
  void gesture(GestureType type);
  void frame_presented(double draw_and_present_s);
  // The input-to-present hook: the display reports each touch's latency to
  // the present that first showed it.
  void input_to_present(double seconds);
  void touchscreen_added();
  void touchscreen_removed();
  void reload(bool applied);
  void error(std::string_view kind);  // touch_open, present, metrics_file, ...

  std::string exposition(std::int64_t now_us);
  // Writes the exposition to `path` through a temporary file and rename(),
  // so a reader never sees half of it.
  bool write_file(const std::string& path, std::int64_t now_us, std::string* why);

 private:
  struct Registry;
  std::unique_ptr<Registry> r_;
  std::int64_t start_us_;
};

}  // namespace fandeck
