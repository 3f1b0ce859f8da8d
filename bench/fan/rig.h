// The bench's fan on a 1280x800 screen, driven only through the Fan's
// intent API with microsecond timestamps, one event per 1/120 s, as the
// daemon's gesture binding would. Each scenario is a function of its own
// (bench/fan/*.cpp) that adds its figures, each named with its unit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

namespace fandeck::bench {

constexpr std::int64_t kStep = 1000000 / 120 + 1;  // one event per 1/120 s
constexpr float kScreenW = 1280, kScreenH = 800;
inline float deg(float d) { return d * kPi / 180; }
inline float to_deg(float r) { return r * 180 / kPi; }

inline glm::vec2 rotate(glm::vec2 v, float rad) {
  return {v.x * std::cos(rad) - v.y * std::sin(rad), v.x * std::sin(rad) + v.y * std::cos(rad)};
}

inline const Part kCover{Part::Kind::cover};
inline Part blade(int i) { return {Part::Kind::blade, i}; }

struct Rig {
  Fan fan;
  std::int64_t t = 0;

  explicit Rig(FanParams p = {}) : fan(demo_catalogue(), p) {
    fan.resize(kScreenW, kScreenH, 0);
    run(0.5);  // the new fan settles into its layout first
    settle(3);
  }
  glm::vec2 x(int p) const { return fan.world().x(p); }
  glm::vec2 ring() const { return x(fan.particles(kCover)[0]); }
  glm::vec2 pivot(Part part) const { return x(fan.particles(part)[0]); }
  // The point `u` of the way from a part's pivot to its tip.
  glm::vec2 on(Part part, float u) const {
    const auto [p, q] = fan.particles(part);
    return x(p) + u * (x(q) - x(p));
  }
  // A blade's angle relative to the cover (radians, wrapped).
  float relative(int i) const { return wrapped_difference(fan.angle(blade(i)), fan.angle(kCover)); }
  void run(double s) { fan.advance_to(t += static_cast<std::int64_t>(s * 1e6)); }
  void step() { fan.advance_to(t += kStep); }
  // Steps until the fan rests (or `limit_s` passes); calls `each` after every
  // step. Returns the seconds it took. At least 0.1 s: an intent's motion
  // shows only once the fan has stepped (Table keeps stepping as long).
  double settle(double limit_s, const std::function<void()>& each = {}) {
    const std::int64_t start = t;
    while ((t - start < 100'000 || !fan.at_rest()) && t - start < static_cast<std::int64_t>(limit_s * 1e6)) {
      step();
      if (each) each();
    }
    return static_cast<double>(t - start) / 1e6;
  }
  // A finger drags `part` from where it grips (`u` along it) along `path(k)`
  // for `steps` events, then lifts with `velocity`.
  void drag(int finger, Part part, float u, int steps, const std::function<glm::vec2(glm::vec2, int)>& path,
            glm::vec2 velocity = {0, 0}, bool lift = true) {
    const glm::vec2 at = on(part, u);
    fan.finger_begin(finger, part, at, t);
    for (int k = 1; k <= steps; ++k) {
      t += kStep;
      fan.finger_move(finger, path(at, k), t);
    }
    if (lift) fan.finger_end(finger, path(at, steps), velocity, t);
  }
};

using Json = nlohmann::ordered_json;

// The scenarios, each adding its figures to `out`.
void measure_drag_and_settle(Json& out);
void measure_settle(Json& out);
void measure_ordering(Json& out);
void measure_step_cost(Json& out);
void measure_detach(Json& out);
void measure_lock(Json& out);
void measure_reorient(Json& out);
void measure_grid(Json& out);
void measure_lucky_shot(Json& out);
void measure_grouping(Json& out);
void measure_bloom_visibility(Json& out);

}  // namespace fandeck::bench
