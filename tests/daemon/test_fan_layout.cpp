// The fan's place and sizes come from the screen: the default fan fits and
// looks the same from 1280x720 to 4K and on a portrait panel.
#include <catch2/catch.hpp>

#include <algorithm>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/settings.h"
#include "daemon/table.h"

using namespace fandeck;

namespace {

struct Screen {
  int width, height;
};
constexpr Screen kScreens[] = {{1280, 720}, {1920, 1080}, {3840, 2160}, {800, 1280}};

bool inside(glm::vec2 p, Screen s) { return p.x >= 0 && p.y >= 0 && p.x <= s.width && p.y <= s.height; }

// A blade's tip corners (the tip is its widest end).
std::array<glm::vec2, 2> tip_corners(const BladeSnapshot& b) {
  const glm::vec2 along = glm::normalize(b.tip - b.pivot), across{-along.y, along.x};
  return {b.tip + 0.5f * b.width_px * across, b.tip - 0.5f * b.width_px * across};
}

void check_inside(const BladeSnapshot& b, Screen s) {
  INFO("blade " << b.id << " tip (" << b.tip.x << ", " << b.tip.y << ")");
  CHECK(inside(b.tip, s));
  for (glm::vec2 c : tip_corners(b)) CHECK(inside(c, s));
}

// How far the open fan reaches from its ring, as a share of the shorter side.
float reach(const FanSnapshot& f, Screen s) {
  float r = glm::length(f.cover.tip - f.cover.pivot);
  for (const BladeSnapshot& b : f.blades) r = std::max(r, glm::length(b.tip - f.cover.pivot));
  return r / static_cast<float>(std::min(s.width, s.height));
}

}  // namespace

TEST_CASE("the default fan opens inside the screen and scales with it, landscape to 4K and portrait") {
  float first_reach = 0;
  for (Screen s : kScreens) {
    INFO(s.width << "x" << s.height);
    Table table(table_options(default_config(), s.width, s.height));
    const FanSnapshot f = table.snapshot();
    REQUIRE(f.open > 0.9f);
    check_inside(f.cover, s);
    for (const BladeSnapshot& b : f.blades) check_inside(b, s);
    const float r = reach(f, s);
    if (first_reach == 0) first_reach = r;
    CHECK(r == Approx(first_reach).epsilon(0.02));
    // The spread of the open fan is the same too, not only the blades' length.
    CHECK(f.blades.back().angle_deg - f.blades.front().angle_deg ==
          Approx(table_options(default_config(), 1920, 1080).fan.open_deg * (f.blades.size() - 1)).margin(3));
  }
}

TEST_CASE("a bloomed category's sub-blades stay inside the screen on every size") {
  for (Screen s : kScreens) {
    INFO(s.width << "x" << s.height);
    Table table(table_options(default_config(), s.width, s.height));
    const int middle = table.fan().blade_count() / 2;
    table.fan().tap({Part::Kind::blade, middle}, table.fan_now_us());
    table.poke();
    for (int i = 0; i < 100 && !table.at_rest(); ++i) table.advance_to(table.now_us() + 50'000);
    const FanSnapshot f = table.snapshot();
    REQUIRE(f.blades[middle].expanded);
    for (const BladeSnapshot& child : f.blades[middle].children) check_inside(child, s);
  }
}

TEST_CASE("sizes in pixels override the screen's fractions") {
  Config c = default_config();
  c.fan.blade_length_px = 500;
  c.fan.sub_blade_width_px = 30;
  for (Screen s : kScreens) {
    const TableOptions t = table_options(c, s.width, s.height);
    CHECK(t.fan.blade_length == 500);
    CHECK(t.fan.sub_width == 30);
    CHECK(t.fan.blade_width == Approx(0.078 * std::min(s.width, s.height)));
  }
  const ConfigLoad loaded = parse_config("[fan]\nblade_length = 0.3\nblade_width_px = 70\n", "sizes.toml");
  REQUIRE(loaded);
  const TableOptions t = table_options(*loaded.config, 1000, 2000);
  CHECK(t.fan.blade_length == Approx(300));
  CHECK(t.fan.blade_width == 70);
  CHECK(t.fan.ring.x == Approx(500));
  CHECK(t.fan.ring.y == Approx(1700));
  CHECK_FALSE(parse_config("[fan]\nblade_length = 0\n", "zero.toml"));
  CHECK_FALSE(parse_config("[fan]\nblade_length = 1.5\n", "big.toml"));
  CHECK_FALSE(parse_config("[fan]\nblade_length_px = 0\n", "zero_px.toml"));
}

TEST_CASE("after a resize the running fan keeps its blades and the next fan is laid out for the new screen") {
  Table table(table_options(default_config(), 1920, 1080));
  const FanSnapshot before = table.snapshot();
  table.resize(1280, 720);
  table.advance_to(table.now_us() + 500'000);
  CHECK(glm::length(table.snapshot().cover.pivot - before.cover.pivot) < 1);
  table.go_home();
  const FanSnapshot after = table.snapshot();
  CHECK(after.cover.pivot.x == Approx(640).margin(2));
  CHECK(after.cover.pivot.y == Approx(0.85 * 720).margin(2));
  CHECK(glm::length(after.blades[5].tip - after.blades[5].pivot) == Approx(0.39 * 720).margin(3));
}
