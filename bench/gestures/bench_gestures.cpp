// bench-gestures: frames per second through the recogniser.
//
// frames_per_s: the largest real trace (the Dell Canvas recording, decoded
// by daemon/'s MtDecoder), the whole surface one part binding everything.
// synthetic_frames_per_s: a busier synthetic session: four people at a 55"
// table on a 120 Hz panel with 0.3 mm noise, each tapping, double tapping,
// dragging and flicking, turning a two-finger hold and long pressing on
// their own parts, for 120 s.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bench/gestures/recognizer_throughput.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "tests/gestures/synthetic_touch.h"

using namespace fandeck;
using namespace fandeck::synthetic;

namespace {

std::vector<TouchFrame> synthetic_session(double seconds) {
  std::vector<Finger> fingers;
  std::int32_t id = 1;
  auto add = [&](double t0, double t1, std::function<Point(double)> path) {
    Finger f;
    f.id = id++;
    f.t_down_ms = t0;
    f.t_lift_ms = t1;
    f.path = std::move(path);
    fingers.push_back(std::move(f));
  };
  for (int person = 0; person < 4; ++person) {
    const double x = 150 + 300.0 * person, y = 340;
    for (double c = person * 170.0; c + 3000 < seconds * 1000; c += 3000) {
      add(c, c + 80, still({x, y}));                                 // tap
      add(c + 400, c + 470, still({x + 60, y}));                     // double tap
      add(c + 600, c + 670, still({x + 62, y + 2}));
      add(c + 900, c + 1300, flick({x - 80, y + 100}, {600, -200}));  // drag, flick
      for (int k = 0; k < 2; ++k) {                                  // two-finger hold, turning
        const double sign = k == 0 ? -1 : 1;
        add(c + 1500 + 20 * k, c + 2100, [=](double t) {
          const double a = 1.5 * t;
          return Point{x + sign * 40 * std::cos(a), y - 150 + sign * 40 * std::sin(a)};
        });
      }
      add(c + 2300, c + 2900, still({x + 100, y + 200}));  // long press
    }
  }
  return render(fingers, {120, 0.25, 0.3, 42, table});
}

}  // namespace

int main() {
  const std::string trace = std::string(FANDECK_TRACES) + "/evemu-devices_dell-canvas-touch_multi.evemu";
  const Recording rec = read_recording(trace);
  const std::vector<TouchFrame> real = decode_all(rec.device, rec.events);
  const Throughput r = measure_throughput(real);

  const std::vector<TouchFrame> frames = synthetic_session(120);
  // Parts: 100 mm columns and rows, a few dozen parts like a fan's blades.
  auto hit = [](const Contact& c) { return static_cast<int>(c.x_mm / 100) * 16 + static_cast<int>(c.y_mm / 100); };
  const Throughput t = measure_throughput(frames, {}, hit);
  double contacts = 0;
  for (const TouchFrame& f : frames) contacts += static_cast<double>(f.contacts.size());
  std::printf("{\"frames_per_s\": %.0f, \"trace\": \"%s\", \"trace_frames\": %zu, \"trace_gestures\": %zu, "
              "\"synthetic_frames_per_s\": %.0f, \"synthetic_frames\": %zu, \"synthetic_contacts_per_frame\": %.2f, "
              "\"synthetic_gestures\": %zu}\n",
              r.frames_per_s, trace.substr(trace.rfind('/') + 1).c_str(), r.frames, r.gestures, t.frames_per_s,
              t.frames, frames.empty() ? 0.0 : contacts / static_cast<double>(frames.size()), t.gestures);
}
