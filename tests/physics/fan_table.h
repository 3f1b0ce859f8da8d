// A simulated table for the fan's scenario tests: the fan, its clock
// (microseconds, one event a little over one step apart) and fingers.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

namespace fandeck::fan_test {

inline float deg(float d) { return d * kPi / 180; }
inline float to_deg(float r) { return r * 180 / kPi; }
constexpr std::int64_t kStep = 1000000 / 120 + 1;  // a little over one step

struct Table {
  Fan fan;
  std::int64_t t = 0;
  explicit Table(FanParams p = {}) : fan(demo_catalogue(), p) {}
  void run(double seconds) {
    t += static_cast<std::int64_t>(seconds * 1e6);
    fan.advance_to(t);
  }
  glm::vec2 x(int particle) const { return fan.world().x(particle); }
  glm::vec2 ring() const { return x(fan.particles({Part::Kind::cover})[0]); }
  // A point at share `along` of a part, where a finger would touch it.
  glm::vec2 on(Part part, float along) const {
    const auto [p, q] = fan.particles(part);
    return x(p) + along * (x(q) - x(p));
  }
  float rel(int i) const {  // blade i from its predecessor (the cover for 0)
    const Part prev = i == 0 ? Part{Part::Kind::cover} : Part{Part::Kind::blade, i - 1};
    return wrapped_difference(fan.angle({Part::Kind::blade, i}), fan.angle(prev));
  }
  // Drag finger `id` from `from` along `path(u)` for `seconds`, then lift it.
  template <class Path>
  float drag(int id, Part part, Path path, double seconds, glm::vec2 release_v = {0, 0}, bool lift = true) {
    REQUIRE(fan.finger_begin(id, part, path(0.0f), t));
    float worst = 0;
    const int n = static_cast<int>(seconds * 120);
    glm::vec2 last = path(0.0f);
    for (int k = 1; k <= n; ++k) {
      t += kStep;
      const glm::vec2 f = path(static_cast<float>(k) / n);
      fan.finger_move(id, f, t);  // steps up to t (toward `last`), then aims at f
      if (k > 6) worst = std::max(worst, glm::length(grip_point(id, part, last) - last));
      last = f;
    }
    if (lift) fan.finger_end(id, path(1.0f), release_v, t);
    return worst;
  }
  // Where the touched point of the part is now (its share along, as touched).
  glm::vec2 grip_point(int, Part part, glm::vec2 f) const {
    const auto [p, q] = fan.particles(part);
    const glm::vec2 a = x(p), d = x(q) - a;
    const float u = std::clamp(glm::dot(f - a, d) / glm::dot(d, d), 0.0f, 1.0f);
    return a + u * d;
  }
};

inline glm::vec2 around(glm::vec2 c, float r, float a) { return c + r * unit_at(a); }


}  // namespace fandeck::fan_test
