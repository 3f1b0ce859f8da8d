// Blade angles by label, for tests that carry a fan's state across a reload.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "physics/fan_snapshot.h"

namespace fandeck::test {

// Label -> blade angle (degrees) of the catalogue's blades.
inline std::map<std::string, float> angles(const FanSnapshot& s) {
  std::map<std::string, float> m;
  for (const BladeSnapshot& b : s.blades) m[b.label] = b.angle_deg;
  return m;
}

// The most any blade both maps have turned, degrees.
inline float worst_turn(const std::map<std::string, float>& before, const std::map<std::string, float>& after) {
  float worst = 0;
  for (const auto& [label, a] : after)
    if (before.count(label)) worst = std::max(worst, std::abs(std::remainder(a - before.at(label), 360.0f)));
  return worst;
}

}  // namespace fandeck::test
