#include "renderer/draw_list.h"

#include <algorithm>
#include <cmath>

namespace fandeck {

namespace {

constexpr int kMaxDepth = 8;             // sub-blade nesting drawn; deeper is bad input
constexpr std::size_t kMaxItems = 4096;  // shapes drawn per frame; more is bad input

void note_rivet(std::vector<Rivet>& rivets, const BladeShape& s) {
  const float r = std::clamp(s.radius() * 0.55f, 3.0f, 14.0f);
  for (auto& k : rivets)
    if (std::abs(k.at.x - s.pivot().x) < 0.5f && std::abs(k.at.y - s.pivot().y) < 0.5f) {
      k.radius = std::max(k.radius, r);
      return;
    }
  rivets.push_back({s.pivot(), r});
}

}  // namespace

void DrawList::flatten(const BladeSnapshot& b, const Style& style, int depth) {
  if (depth > kMaxDepth || all_.size() >= kMaxItems) return;
  for (const auto& child : b.children) flatten(child, style, depth + 1);
  if (auto s = BladeShape::from(b, style.pivot_width_ratio)) all_.push_back({&b, *s, false, depth});
}

void DrawList::build(const FanSnapshot& fan, const Style& style) {
  all_.clear(), visible_.clear(), rivets_.clear();
  // The snapshot's order (bottom to top) where it names every part once;
  // otherwise catalogue order with the cover last.
  const int n = static_cast<int>(fan.blades.size());
  bool ordered = fan.order.size() == fan.blades.size() + 1;
  std::vector<bool> seen(fan.blades.size() + 1, false);
  for (int k : fan.order) {
    if (k < -1 || k >= n || seen[k + 1]) ordered = false;
    if (!ordered) break;
    seen[k + 1] = true;
  }
  auto cover = [&] {
    if (auto s = BladeShape::from(fan.cover, style.pivot_width_ratio)) all_.push_back({&fan.cover, *s, true, 0});
  };
  if (ordered) {
    for (int k : fan.order) k < 0 ? cover() : flatten(fan.blades[k], style, 0);
  } else {
    for (const auto& b : fan.blades) flatten(b, style, 0);
    cover();
  }
  for (const auto& b : fan.leaving) flatten(b, style, 0);  // a reload's removed blades, flying out on top
  for (std::size_t i = 0; i < all_.size(); ++i) {
    const DrawItem& it = all_[i];
    if (it.blade->attached && it.depth == 0) note_rivet(rivets_, it.shape);
    // The quarter pixel of slack lets identical shapes (a stack) hide each
    // other despite rounding.
    bool hidden = false;
    for (std::size_t j = i + 1; j < all_.size() && !hidden; ++j) hidden = all_[j].shape.covers(it.shape, -0.25f);
    if (!hidden) visible_.push_back(it);
  }
}

}  // namespace fandeck
