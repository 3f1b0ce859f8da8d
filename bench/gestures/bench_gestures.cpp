// bench-gestures: frames per second through the recogniser.
//
// Until daemon/ decodes the traces, the stream is a synthetic session: four
// people at a 55" table on a 120 Hz panel with 0.3 mm noise, each tapping,
// double tapping, dragging and flicking, turning a two-finger hold and long
// pressing on their own parts, for 120 s. To measure a trace instead, pass
// its frames to measure_throughput() (bench/gestures/recognizer_throughput.h).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bench/gestures/recognizer_throughput.h"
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
  const std::vector<TouchFrame> frames = synthetic_session(120);
  // Parts: 100 mm columns and rows, a few dozen parts like a fan's blades.
  auto hit = [](const Contact& c) { return static_cast<int>(c.x_mm / 100) * 16 + static_cast<int>(c.y_mm / 100); };
  const Throughput t = measure_throughput(frames, {}, hit);
  double contacts = 0;
  for (const TouchFrame& f : frames) contacts += static_cast<double>(f.contacts.size());
  std::printf("{\"frames_per_s\": %.0f, \"frames\": %zu, \"contacts_per_frame\": %.2f, \"gestures\": %zu, "
              "\"passes\": %d, \"source\": \"synthetic\"}\n",
              t.frames_per_s, t.frames, frames.empty() ? 0.0 : contacts / static_cast<double>(frames.size()),
              t.gestures, t.passes);
}
