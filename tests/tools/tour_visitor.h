// A scripted visitor at a virtual 1920x1080 touch panel, for writing the
// bundled tour (tests/tools/make_tour.cpp). The visitor looks before each
// touch: every touch point is taken from the live fan (a Table fed the very
// frames being recorded), so a recording stays right for the fan's geometry
// and the generator can be re-run whenever the fan changes. Deterministic:
// the same fan gives the same bytes.
#pragma once

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "tests/tools/touch_panel.h"

namespace fandeck::test {

inline Part cover() { return {Part::Kind::cover, -1, -1}; }
inline Part blade(int i) { return {Part::Kind::blade, i, -1}; }
inline Part sub_blade(int i, int j) { return {Part::Kind::sub_blade, i, j}; }

inline glm::vec2 rotate(glm::vec2 v, float rad) {
  return {v.x * std::cos(rad) - v.y * std::sin(rad), v.x * std::sin(rad) + v.y * std::cos(rad)};
}

struct Visitor {
  static constexpr int W = 1920, H = 1080;
  static constexpr std::int64_t frame_us = 8000;  // a 125 Hz panel

  TouchPanel panel{W, H, 4};
  Table table;
  std::unique_ptr<MtDecoder> decoder;
  std::size_t fed = 0;
  std::int64_t t = 0;
  std::map<int, glm::vec2> fingers;
  int next_id = 100;

  explicit Visitor(const Config& config) : table(table_options(config, W, H)) {
    decoder = std::make_unique<MtDecoder>(panel.recording().device);
  }

  void tick() {
    panel.frame(t, fingers);
    auto& ev = panel.recording().events;
    for (; fed < ev.size(); ++fed)
      if (auto f = decoder->feed(ev[fed])) table.feed(*f);
    table.advance_to(t);
    t += frame_us;
  }
  // Runs for `ms`, calling `at(u)` with u from 0 to 1 before each frame.
  void during(int ms, const std::function<void(float)>& at = {}) {
    const std::int64_t start = t, end = t + ms * 1000LL;
    while (t < end) {
      if (at) at(static_cast<float>(t - start) / static_cast<float>(end - start));
      tick();
    }
  }
  int down(glm::vec2 p) {
    fingers[next_id] = p;
    return next_id++;
  }
  void up(int id) { fingers.erase(id); }

  FanSnapshot look() const { return table.snapshot(); }
  const BladeSnapshot& shape_of(const FanSnapshot& s, Part part) const {
    if (part.kind == Part::Kind::cover) return s.cover;
    const BladeSnapshot& b = s.blades[static_cast<std::size_t>(part.blade)];
    return part.kind == Part::Kind::sub_blade ? b.children[static_cast<std::size_t>(part.sub)] : b;
  }
  // A point on `part` that the fan's own hit test agrees is on it.
  glm::vec2 on(Part part, float along) {
    const FanSnapshot s = look();
    const BladeSnapshot& b = shape_of(s, part);
    for (float f : {along, along - 0.1f, along + 0.05f, along - 0.2f, along - 0.3f, 0.5f, 0.95f, 0.7f, 0.3f}) {
      const glm::vec2 p = b.pivot + f * (b.tip - b.pivot);
      if (table.fan().hit_test(p) == part) return p;
    }
    std::fprintf(stderr, "make-tour: at %.0f ms no point of part %d/%d/%d is on it\n", t / 1000.0,
                 static_cast<int>(part.kind), part.blade, part.sub);
    return b.pivot + along * (b.tip - b.pivot);
  }
  void tap(glm::vec2 p, int ms = 90) {
    const int id = down(p);
    during(ms);
    up(id);
  }
  // Drags along the arc about `centre` by `turn` radians in `ms`, then holds
  // still for `hold_ms` before lifting (a release without a flick).
  void arc(glm::vec2 from, glm::vec2 centre, float turn, int ms, int hold_ms = 150) {
    const int id = down(from);
    during(ms, [&](float u) { fingers[id] = centre + rotate(from - centre, u * turn); });
    fingers[id] = centre + rotate(from - centre, turn);
    during(hold_ms);
    up(id);
  }
  void say(const char* scene) {
    const FanSnapshot s = look();
    int detached = 0, expanded = 0;
    for (auto& b : s.blades) {
      detached += !b.attached;
      expanded += b.expanded;
    }
    std::printf("%8.1f ms  %-36s open %.2f locked %d grid %d detached %d expanded %d cover (%.0f, %.0f) %.1f deg\n",
                t / 1000.0, scene, s.open, s.locked, s.grid, detached, expanded, s.cover.pivot.x, s.cover.pivot.y,
                s.cover.angle_deg);
  }
};

}  // namespace fandeck::test
