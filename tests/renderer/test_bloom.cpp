// Scene 2's bloom as a visitor sees it: the fan driven through its intent
// API, its frame laid out by the renderer's own DrawList (bottom to top), each
// pixel of a shape seen when it is on the screen and no later shape covers it.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "physics/angle.h"
#include "physics/fan.h"
#include "renderer/draw_list.h"

using namespace fandeck;

namespace {

constexpr std::int64_t kStep = 1000000 / 120 + 1;

struct Screen {
  float w, h;
};

// The fan on a w x h screen, sized as the daemon sizes it (ring at 0.5 x
// 0.85, blades 0.39 of the shorter side, the fan's own proportions).
struct Scene {
  Screen screen;
  Fan fan;
  std::int64_t t = 0;
  explicit Scene(Screen s) : screen(s), fan(demo_catalogue(), params(s)) {
    fan.resize(s.w, s.h, 0);
    run(2);
  }
  static FanParams params(Screen s) {
    FanParams p;
    const float k = 0.39f * std::min(s.w, s.h) / p.blade_length;
    p.ring = {0.5f * s.w, 0.85f * s.h};
    p.blade_length *= k, p.blade_width *= k, p.sub_length *= k, p.sub_width *= k;
    return p;
  }
  void run(double seconds) {
    for (const std::int64_t end = t + static_cast<std::int64_t>(seconds * 1e6); t < end;) fan.advance_to(t += kStep);
  }
};

struct Frame {
  FanSnapshot snap;
  DrawList list;
  Screen screen;
  explicit Frame(const Scene& s) : snap(s.fan.snapshot()), screen(s.screen) { list.build(snap, Style{}); }
  // The drawn item of a snapshot blade, or -1 (wholly hidden).
  int item(const BladeSnapshot& b) const {
    for (std::size_t i = 0; i < list.items().size(); ++i)
      if (list.items()[i].blade == &b) return static_cast<int>(i);
    return -1;
  }
  bool on_screen(glm::vec2 p) const { return p.x >= 0 && p.y >= 0 && p.x <= screen.w && p.y <= screen.h; }
  bool seen(int item, glm::vec2 p) const {
    const auto& items = list.items();
    if (!on_screen(p)) return false;
    for (std::size_t j = static_cast<std::size_t>(item) + 1; j < items.size(); ++j)
      if (items[j].shape.distance(p) < 0) return false;
    return true;
  }
  // Share (0..1) of a blade's pixels that are seen.
  double visible(const BladeSnapshot& b) const {
    const int i = item(b);
    if (i < 0) return 0;
    const BladeShape& s = list.items()[static_cast<std::size_t>(i)].shape;
    const glm::vec2 tip = s.pivot() + s.length() * s.axis();
    const glm::vec2 lo = glm::min(s.pivot(), tip) - s.tip_width(), hi = glm::max(s.pivot(), tip) + s.tip_width();
    long all = 0, seen_px = 0;
    for (float y = std::floor(lo.y) + 0.5f; y < hi.y; y += 1)
      for (float x = std::floor(lo.x) + 0.5f; x < hi.x; x += 1)
        if (s.distance({x, y}) < 0) ++all, seen_px += seen(i, {x, y});
    return all ? static_cast<double>(seen_px) / static_cast<double>(all) : 0;
  }
  // The band the label is drawn in (along the axis, the outer half, a few
  // pixels either side of it) is seen whole.
  bool label_seen(const BladeSnapshot& b) const {
    const int i = item(b);
    if (i < 0) return false;
    const BladeShape& s = list.items()[static_cast<std::size_t>(i)].shape;
    for (float u = 0.5f; u <= 0.95f; u += 0.01f)
      for (float v : {-4.0f, 0.0f, 4.0f})
        if (!seen(i, s.pivot() + u * s.length() * s.axis() + v * s.normal())) return false;
    return true;
  }
};

double least_visible_sub_blade(const Frame& f, int category) {
  double least = 1;
  for (const BladeSnapshot& child : f.snap.blades[static_cast<std::size_t>(category)].children)
    least = std::min(least, f.visible(child));
  return least;
}

}  // namespace

TEST_CASE("every sub-blade of a bloomed category is at least 60 % visible and its label band is seen, "
          "whichever category blooms, on a landscape and a portrait screen") {
  for (Screen screen : {Screen{1280, 800}, Screen{800, 1280}}) {
    const int n = Scene(screen).fan.blade_count();
    for (int c = 0; c < n; ++c) {
      Scene s(screen);
      s.fan.tap({Part::Kind::blade, c}, s.t);
      s.run(3);
      REQUIRE(s.fan.expanded(c));
      const Frame f(s);
      INFO("screen " << screen.w << "x" << screen.h << ", category " << c);
      CHECK(least_visible_sub_blade(f, c) >= 0.6);
      for (const BladeSnapshot& child : f.snap.blades[static_cast<std::size_t>(c)].children) CHECK(f.label_seen(child));
      CHECK(f.label_seen(f.snap.blades[static_cast<std::size_t>(c)]));  // the category's own label too
    }
  }
}

TEST_CASE("a category bloomed after another is drawn above it, so its sub-blades show; tapping again folds them") {
  Scene s({1280, 800});
  s.fan.tap({Part::Kind::blade, 4}, s.t);
  s.run(3);
  s.fan.tap({Part::Kind::blade, 3}, s.t);  // the one before it, which catalogue order would draw beneath
  s.run(3);
  {
    const Frame f(s);
    const auto& o = f.snap.order;
    CHECK(std::find(o.begin(), o.end(), 3) > std::find(o.begin(), o.end(), 4));
    CHECK(least_visible_sub_blade(f, 3) >= 0.6);
  }
  s.fan.tap({Part::Kind::blade, 3}, s.t);
  s.run(3);
  const Frame f(s);
  CHECK_FALSE(s.fan.expanded(3));
  CHECK(least_visible_sub_blade(f, 3) == 0);  // folded: wholly under its blade
  CHECK(least_visible_sub_blade(f, 4) >= 0.6);
}

TEST_CASE("a bloomed sub-blade is touched where it shows, leafs toward the next one and stays where it is left") {
  Scene s({1280, 800});
  s.fan.tap({Part::Kind::blade, 3}, s.t);
  s.run(3);
  const Part sub{Part::Kind::sub_blade, 3, 4}, next{Part::Kind::sub_blade, 3, 5};
  const auto [hinge_p, tip_p] = s.fan.particles(sub);
  const glm::vec2 hinge = s.fan.world().x(hinge_p);
  const float reach = 0.85f * glm::length(s.fan.world().x(tip_p) - hinge), a0 = s.fan.angle(sub);
  const float gap0 = wrapped_difference(s.fan.angle(next), a0);
  REQUIRE(s.fan.hit_test(hinge + reach * unit_at(a0)) == sub);
  const float turn = 0.5f * gap0;  // half way to the next sub-blade
  REQUIRE(s.fan.finger_begin(1, sub, hinge + reach * unit_at(a0), s.t));
  for (int k = 1; k <= 30; ++k) {
    s.t += kStep;
    s.fan.finger_move(1, hinge + reach * unit_at(a0 + turn * static_cast<float>(k) / 30), s.t);
  }
  s.fan.finger_end(1, hinge + reach * unit_at(a0 + turn), {0, 0}, s.t);
  s.run(3);
  CHECK(wrapped_difference(s.fan.angle(sub), a0) == Approx(turn).margin(0.02));  // within about 1 degree
  CHECK(wrapped_difference(s.fan.angle(next), s.fan.angle(sub)) > 0);           // still in order
  CHECK(s.fan.expanded(3));
}

TEST_CASE("folded sub-blades lie wholly under their category blade and nothing is off the screen, "
          "in the fan, the closed fan and the grid") {
  auto check_folded = [](const Scene& s, const char* what) {
    const Frame f(s);
    INFO(what << " on " << s.screen.w << "x" << s.screen.h);
    for (const DrawItem& it : f.list.items()) {
      CHECK(it.depth == 0);  // no sub-blade shows: no tab past any tip
      const BladeShape& sh = it.shape;
      for (float u = 0; u <= 1; u += 0.05f)
        for (float v : {-0.5f, 0.5f}) {
          const glm::vec2 p = sh.pivot() + u * sh.length() * sh.axis() + v * sh.width_at(u * sh.length()) * sh.normal();
          CHECK(f.on_screen(p));
        }
    }
  };
  for (Screen screen : {Screen{1280, 800}, Screen{800, 1280}}) {
    Scene open(screen);
    open.fan.tap({Part::Kind::blade, 6}, open.t);  // bloomed, then folded again
    open.run(3);
    open.fan.tap({Part::Kind::blade, 6}, open.t);
    open.run(3);
    check_folded(open, "the open fan");
    Scene closed(screen);
    closed.fan.tap({Part::Kind::cover}, closed.t);
    closed.run(3);
    check_folded(closed, "the closed fan");
    Scene grid(screen);
    grid.fan.tap({Part::Kind::blade, 2}, grid.t);  // a bloom folds as the blades fly into the grid
    grid.run(3);
    REQUIRE(grid.fan.set_grid(true, grid.t));
    grid.run(4);
    check_folded(grid, "the grid");
  }
}
