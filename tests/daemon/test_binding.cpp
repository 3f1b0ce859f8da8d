// The gesture binding, one gesture at a time, with a virtual panel whose
// units are screen pixels (so a finger's position is exact).
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "physics/angle.h"
#include "tests/tools/touch_panel.h"

using namespace fandeck;

namespace {

struct Hand {
  test::TouchPanel panel{1920, 1080, 4};
  MtDecoder decoder{panel.recording().device};
  Table table{table_options(default_config(), 1920, 1080)};
  std::size_t fed = 0;
  std::int64_t t = 1'000'000;
  std::map<int, glm::vec2> fingers;

  void frames(int ms) {
    for (std::int64_t end = t + ms * 1000LL; t < end; t += 8000) {
      panel.frame(t, fingers);
      auto& ev = panel.recording().events;
      for (; fed < ev.size(); ++fed)
        if (auto f = decoder.feed(ev[fed])) table.feed(*f);
      table.advance_to(t);
    }
  }
  glm::vec2 on_blade(int i, float along) const {
    FanSnapshot s = table.snapshot();
    return s.blades[static_cast<std::size_t>(i)].pivot + along * (s.blades[static_cast<std::size_t>(i)].tip - s.blades[static_cast<std::size_t>(i)].pivot);
  }
  glm::vec2 on_cover(float along) const {
    FanSnapshot s = table.snapshot();
    return s.cover.pivot + along * (s.cover.tip - s.cover.pivot);
  }
};

}  // namespace

TEST_CASE("binding: a drag on a blade grabs it and the grabbed point follows the finger") {
  Hand h;
  h.frames(500);
  const glm::vec2 p = h.on_blade(6, 0.9f);
  REQUIRE(h.table.fan().hit_test(p) == Part{Part::Kind::blade, 6, -1});
  h.fingers[1] = p;
  h.frames(50);
  const glm::vec2 to = p + glm::vec2{-60, 20};
  for (int k = 1; k <= 30; ++k) {  // 60 px in 240 ms
    h.fingers[1] = p + (to - p) * (k / 30.0f);
    h.frames(8);
  }
  h.frames(100);
  // The blade swings about its rivet to lie under the finger (which slides
  // along it, as on a real fan deck): the finger is on the blade's axis.
  const BladeSnapshot b = h.table.snapshot().blades[6];
  CHECK(segment_distance(to, b.pivot, b.tip) < 6.0f);
  h.fingers.clear();
  h.frames(100);
}

TEST_CASE("binding: a tap on the cover toggles the fan; a tap on a blade blooms it") {
  Hand h;
  h.frames(500);
  const float open0 = h.table.snapshot().open;
  h.fingers[1] = h.on_cover(0.7f);
  h.frames(80);
  h.fingers.clear();
  h.frames(1500);
  CHECK(std::abs(h.table.snapshot().open - open0) > 0.8f);
  h.fingers[2] = h.on_cover(0.7f);
  h.frames(80);
  h.fingers.clear();
  h.frames(1500);
  CHECK(std::abs(h.table.snapshot().open - open0) < 0.1f);
  h.fingers[3] = h.on_blade(4, 0.9f);
  h.frames(80);
  h.fingers.clear();
  h.frames(200);
  CHECK_FALSE(h.table.snapshot().blades[4].expanded);  // the double-tap window is still open
  h.frames(400);
  CHECK(h.table.snapshot().blades[4].expanded);
}

TEST_CASE("binding: a double tap on a blade re-orients the fan until it lies level") {
  Hand h;
  h.frames(500);
  const glm::vec2 p = h.on_blade(2, 0.9f);
  for (int tap = 0; tap < 2; ++tap) {
    h.fingers[10 + tap] = p;
    h.frames(70);
    h.fingers.clear();
    h.frames(120);
  }
  h.frames(3000);
  const FanSnapshot s = h.table.snapshot();
  // Level on screen (its label reads left to right), within a few degrees.
  CHECK(std::abs(std::sin(s.blades[2].angle_deg * 3.14159265f / 180)) < std::sin(5 * 3.14159265f / 180));
  CHECK_FALSE(s.blades[2].expanded);  // a double tap is not two taps
}

TEST_CASE("binding: a long press on the cover toggles the grid; not while it holds a torn blade") {
  Hand h;
  h.frames(500);
  h.fingers[1] = h.on_cover(0.6f);
  h.frames(700);
  h.fingers.clear();
  h.frames(1500);
  CHECK(h.table.snapshot().grid);
  h.fingers[2] = h.on_cover(0.6f);
  h.frames(700);
  h.fingers.clear();
  h.frames(1500);
  CHECK_FALSE(h.table.snapshot().grid);
}

TEST_CASE("binding: two fingers held on the cover lock the fan and move it as one") {
  Hand h;
  h.frames(500);
  const glm::vec2 a = h.on_cover(0.45f), b = h.on_cover(0.8f);
  h.fingers[1] = a;
  h.fingers[2] = b;
  h.frames(300);
  CHECK(h.table.snapshot().locked);
  const FanSnapshot before = h.table.snapshot();
  for (int k = 1; k <= 60; ++k) {
    h.fingers[1] = a + glm::vec2{2.0f * k, 0};
    h.fingers[2] = b + glm::vec2{2.0f * k, 0};
    h.frames(8);
  }
  h.frames(400);
  const FanSnapshot after = h.table.snapshot();
  // Everything moved about 120 px right, blades keeping their places.
  CHECK(after.cover.pivot.x - before.cover.pivot.x == Approx(120).margin(15));
  for (std::size_t i = 0; i < after.blades.size(); ++i)
    CHECK(after.blades[i].angle_deg - after.cover.angle_deg ==
          Approx(before.blades[i].angle_deg - before.cover.angle_deg).margin(3));
  h.fingers.clear();
  h.frames(300);
  CHECK_FALSE(h.table.snapshot().locked);
}

// What the mocked-device tests (tests/umock) do when a touchscreen is
// unplugged mid-drag, without umockdev: a real drag on the cover, cut after
// 60 frames by the decoder's cancel-all, and the fan must come to rest.
TEST_CASE("binding: a real drag on the cover cut off mid-way by a cancel leaves the fan at rest") {
  Recording rec = read_recording(std::string(FANDECK_TRACES) + "/evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu");
  MtDecoder decoder(rec.device);
  std::vector<TouchFrame> frames;
  int reports = 0;
  for (const RawEvent& ev : rec.events) {
    if (auto f = decoder.feed(ev)) frames.push_back(*f);
    if (ev.type == EV_SYN && ev.code == SYN_REPORT && ++reports == 60) break;
  }
  REQUIRE(!frames.empty());
  TableOptions o;  // the first touch lands on the middle of the cover
  const FanSnapshot fan = Table(o).snapshot();
  const glm::vec2 mid = (fan.cover.pivot + fan.cover.tip) * 0.5f;
  const Contact& first = frames.front().contacts[0];
  o.calibration = {1, 0, mid.x / o.width - first.nx, 0, 1, mid.y / o.height - first.ny};
  Table table(o);
  for (const TouchFrame& f : frames) table.feed(f);
  REQUIRE_FALSE(table.fan().at_rest());  // the finger holds the fan
  auto cancel = decoder.cancel_all(frames.back().t_us + 8000);
  REQUIRE(cancel);
  table.feed(*cancel);
  table.advance_to(cancel->t_us + 10'000'000);
  CHECK(table.fan().at_rest());
}
