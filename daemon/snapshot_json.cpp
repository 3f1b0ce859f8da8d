#include "daemon/snapshot_json.h"

#include <cmath>

namespace fandeck {

namespace {

double r2(double v) { return std::round(v * 100) / 100; }

nlohmann::ordered_json point(glm::vec2 p) { return nlohmann::ordered_json::array({r2(p.x), r2(p.y)}); }

nlohmann::ordered_json blade(const BladeSnapshot& b, bool with_children) {
  nlohmann::ordered_json j;
  j["id"] = b.id;
  j["label"] = b.label;
  j["pivot"] = point(b.pivot);
  j["tip"] = point(b.tip);
  j["angle_deg"] = r2(b.angle_deg);
  j["attached"] = b.attached;
  j["expanded"] = b.expanded;
  if (with_children) {
    auto& c = j["children"] = nlohmann::ordered_json::array();
    for (const BladeSnapshot& child : b.children) c.push_back(blade(child, false));
  }
  return j;
}

}  // namespace

nlohmann::ordered_json to_json(const FanSnapshot& s) {
  nlohmann::ordered_json fan;
  fan["open"] = r2(s.open);
  fan["locked"] = s.locked;
  fan["grid"] = s.grid;
  fan["cover"] = {{"pivot", point(s.cover.pivot)}, {"tip", point(s.cover.tip)}, {"angle_deg", r2(s.cover.angle_deg)}};
  auto& blades = fan["blades"] = nlohmann::ordered_json::array();
  for (const BladeSnapshot& b : s.blades) blades.push_back(blade(b, true));
  // Blades a reload removed, while they fly off screen (absent otherwise).
  if (!s.leaving.empty()) {
    auto& leaving = fan["leaving"] = nlohmann::ordered_json::array();
    for (const BladeSnapshot& b : s.leaving) leaving.push_back(blade(b, false));
  }
  nlohmann::ordered_json j;
  j["t_ms"] = std::round(s.t_ms * 10) / 10;
  j["fan"] = std::move(fan);
  return j;
}

}  // namespace fandeck
