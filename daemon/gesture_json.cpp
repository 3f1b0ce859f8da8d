#include "daemon/gesture_json.h"

#include <cmath>

namespace fandeck {

namespace {
double r1(double v) { return std::round(v * 10) / 10; }
}  // namespace

nlohmann::ordered_json to_json(const Gesture& g, ScreenSize s) {
  nlohmann::ordered_json j;
  j["t_ms"] = std::round(g.t_us / 100.0) / 10;
  j["type"] = std::string(to_string(g.type));
  j["contacts"] = g.contacts;
  j["x"] = r1(g.nx * s.width);
  j["y"] = r1(g.ny * s.height);
  switch (g.type) {
    case GestureType::drag_move:
    case GestureType::drag_end:
    case GestureType::flick:
    case GestureType::hold2_move:
    case GestureType::hold2_end:
      j["vx"] = r1(g.vnx_s * s.width);
      j["vy"] = r1(g.vny_s * s.height);
      break;
    default:
      break;
  }
  if (g.type == GestureType::hold2_move || g.type == GestureType::hold2_end) {
    j["dx"] = r1(g.dnx * s.width);
    j["dy"] = r1(g.dny * s.height);
    j["rotation_deg"] = r1(g.rotation_rad * 180 / M_PI);
  }
  return j;
}

}  // namespace fandeck
