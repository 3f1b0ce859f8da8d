#include "daemon/frame_json.h"

#include <cmath>

namespace fandeck {

namespace {
double rounded(double v, double scale) { return std::round(v * scale) / scale; }
}  // namespace

const char* to_string(ContactState s) {
  switch (s) {
    case ContactState::down: return "down";
    case ContactState::move: return "move";
    case ContactState::up: return "up";
  }
  return "?";
}

nlohmann::ordered_json to_json(const TouchFrame& f) {
  nlohmann::ordered_json j;
  j["t_us"] = f.t_us;
  auto& contacts = j["contacts"] = nlohmann::ordered_json::array();
  for (const Contact& c : f.contacts) {
    nlohmann::ordered_json o;
    o["id"] = c.id;
    o["slot"] = c.slot;
    o["state"] = to_string(c.state);
    o["palm"] = c.palm;
    if (c.cancelled) o["cancelled"] = true;
    o["x"] = c.x;
    o["y"] = c.y;
    o["x_mm"] = rounded(c.x_mm, 1e3);
    o["y_mm"] = rounded(c.y_mm, 1e3);
    o["nx"] = rounded(c.nx, 1e6);
    o["ny"] = rounded(c.ny, 1e6);
    contacts.push_back(std::move(o));
  }
  return j;
}

}  // namespace fandeck
