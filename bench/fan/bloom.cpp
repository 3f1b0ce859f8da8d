// Scene 2's bloom: how much of each bloomed sub-blade a visitor sees.
//
// The frame's shapes in the renderer's own draw order (renderer/DrawList,
// bottom to top, hidden ones left out), sampled per pixel: a sub-blade's
// pixel is visible if it is on the screen and no later shape covers it.
// Following the DrawList means a new draw order (the bloomed family on top,
// a snapshot `order` field) is measured as drawn, with no change here.
#include <cmath>

#include "bench/fan/rig.h"
#include "renderer/draw_list.h"

namespace fandeck::bench {

namespace {

// Visible share (0..1) of `item` of `list`: its pixels on screen not under
// any later item, over all its pixels.
double visible_share(const std::vector<DrawItem>& list, std::size_t item) {
  const BladeShape& s = list[item].shape;
  const glm::vec2 tip = s.pivot() + s.length() * s.axis();
  const float grow = s.tip_width() + s.radius();
  const glm::vec2 lo = glm::min(s.pivot(), tip) - grow, hi = glm::max(s.pivot(), tip) + grow;
  long all = 0, seen = 0;
  for (float y = std::floor(lo.y) + 0.5f; y < hi.y; y += 1)
    for (float x = std::floor(lo.x) + 0.5f; x < hi.x; x += 1) {
      const glm::vec2 p{x, y};
      if (s.distance(p) >= 0) continue;
      ++all;
      if (x < 0 || y < 0 || x > kScreenW || y > kScreenH) continue;
      bool covered = false;
      for (std::size_t j = item + 1; j < list.size() && !covered; ++j) covered = list[j].shape.distance(p) < 0;
      seen += !covered;
    }
  return all ? static_cast<double>(seen) / static_cast<double>(all) : 0;
}

// The least visible sub-blade of category `c`, bloomed alone (0..1).
double bloom_min_share(int c) {
  Rig rig;
  rig.fan.tap(blade(c), rig.t);
  rig.settle(6);
  const FanSnapshot snap = rig.fan.snapshot();
  DrawList list;
  list.build(snap, Style{});
  const auto& items = list.items();
  double least = 1;
  for (const BladeSnapshot& child : snap.blades[c].children) {
    double share = 0;  // wholly hidden: not in the list
    for (std::size_t i = 0; i < items.size(); ++i)
      if (items[i].blade == &child) share = visible_share(items, i);
    least = std::min(least, share);
  }
  return least;
}

}  // namespace

void measure_bloom_visibility(Json& out) {
  Json by_category = Json::array();
  double least = 1;
  const int n = Rig{}.fan.blade_count();
  for (int c = 0; c < n; ++c) {
    const double share = bloom_min_share(c);
    least = std::min(least, share);
    by_category.push_back(std::round(1000 * share) / 10);
  }
  out["bloom_visible_min_pct"] = 100 * least;
  out["bloom_visible_min_pct_by_category"] = by_category;
}

}  // namespace fandeck::bench
