// One test per transition of the group state machine and the tap window
// (gestures/STATE_MACHINE.md). Default config: slop 4 mm, double tap 300 ms
// / 40 ms / 20 mm, long press 500 ms, tap max 800 ms, hold2 180 ms.
#include <catch2/catch.hpp>

#include "tests/gestures/run.h"

using namespace fandeck;
using namespace fandeck::synthetic;
using S = GroupState;
using V = std::vector<std::string>;

TEST_CASE("transition idle -down-> touch", "[transition]") {
  Run run;
  CHECK(run.feed(0, {down(1, 100, 100)}).empty());
  CHECK(run.state() == S::touch);
}

TEST_CASE("transition touch -lift-> done: tap at once where no double tap is bound", "[transition]") {
  Run run(all_but_double());
  run.feed(0, {down(1, 100, 100)});
  run.feed(10, {move(1, 101, 100)});
  const auto g = run.feed(60, {up(1, 101, 100)});
  REQUIRE(types(g) == V{"tap"});
  CHECK(g[0].t_us == 60000);
  CHECK(g[0].x_mm == 100);  // where it landed
  CHECK(g[0].contacts == std::vector<std::int32_t>{1});
  CHECK(run.state() == std::nullopt);  // done, then removed with its last contact
}

TEST_CASE("transition touch -lift-> done: the tap waits for the window where double tap is bound", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  CHECK(run.feed(60, {up(1, 100, 100)}).empty());
  CHECK(run.r.tap_pending(0));
  CHECK(run.r.next_deadline() == 360001);
  CHECK(run.tick(360).empty());  // a landing at exactly 300 ms would still pair
  const auto g = run.tick(361);
  REQUIRE(types(g) == V{"tap"});
  CHECK(g[0].t_us == 360001);
  CHECK(g[0].t_start_us == 0);
  CHECK_FALSE(run.r.tap_pending(0));
}

TEST_CASE("transition touch -lift-> done: held past tap_max is no tap", "[transition]") {
  RecognizerConfig config;
  Bindings b = all_but_double();
  b.long_press = false;
  Run run(config, {}, binds(b));
  run.feed(0, {down(1, 100, 100)});
  run.feed(400, {move(1, 100.5, 100)});
  CHECK(run.feed(801, {up(1, 100.5, 100)}).empty());
  Run quick(config, {}, binds(b));
  quick.feed(0, {down(1, 100, 100)});
  CHECK(types(quick.feed(800, {up(1, 100, 100)})) == V{"tap"});
}

TEST_CASE("transition touch -slop-> drag: drag_begin past the slop", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  CHECK(run.feed(10, {move(1, 103.9, 100)}).empty());  // 3.9 mm: still a touch
  CHECK(run.state() == S::touch);
  const auto g = run.feed(20, {move(1, 104.1, 100)});
  REQUIRE(types(g) == V{"drag_begin"});
  CHECK(g[0].x_mm == 104.1);
  CHECK(g[0].x0_mm == 100);
  CHECK(run.state() == S::drag);
}

TEST_CASE("transition touch -slop-> drag without a drag binding: silent, but no tap", "[transition]") {
  Bindings b = all_but_double();
  b.drag = false;
  b.flick = false;
  Run run(b);
  run.feed(0, {down(1, 100, 100)});
  CHECK(run.feed(20, {move(1, 110, 100)}).empty());
  CHECK(run.state() == S::drag);
  CHECK(run.feed(40, {up(1, 110, 100)}).empty());
}

TEST_CASE("transition touch -long_press_timeout-> long_pressed", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(100, {move(1, 101, 101)});
  CHECK(run.r.next_deadline() == 500000);
  CHECK(run.tick(499.999).empty());
  const auto g = run.tick(500);
  REQUIRE(types(g) == V{"long_press"});
  CHECK(g[0].t_us == 500000);
  CHECK(g[0].x_mm == 101);
  CHECK(run.state() == S::long_pressed);
}

TEST_CASE("transition touch -long_press_timeout-> fires from a frame too, before the frame's own events",
          "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  const auto g = run.feed(520, {up(1, 100, 100)});
  CHECK(types(g) == V{"long_press"});  // and the lift after it is no tap
}

TEST_CASE("transition touch -join-> two_down where hold2 is bound", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  CHECK(run.feed(30, {move(1, 100, 100), down(2, 140, 100)}).empty());
  CHECK(run.state() == S::two_down);
}

TEST_CASE("transition touch -join-> touch: a passenger where hold2 is not bound", "[transition]") {
  Bindings b = all_but_double();
  b.hold2 = false;
  Run run(b);
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  CHECK(run.state() == S::touch);
  CHECK(types(run.feed(60, {up(1, 100, 100), move(2, 140, 100)})) == V{"tap"});  // the lead decides
  CHECK(run.feed(90, {up(2, 140, 100)}).empty());
}

TEST_CASE("transition touch -cancel-> done: cancel", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  Contact c = up(1, 100, 100);
  c.cancelled = true;
  const auto g = run.feed(30, {c});
  REQUIRE(types(g) == V{"cancel"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1});
  CHECK(run.r.tracked_contacts() == 0);
}

// --- the tap window (per part) -------------------------------------------

TEST_CASE("transition idle -down in the tap window-> second_touch", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  CHECK(run.feed(200, {down(2, 110, 100)}).empty());
  CHECK(run.state() == S::second_touch);
  CHECK_FALSE(run.r.tap_pending(0));
}

TEST_CASE("transition tap window -down too far-> tap, then a new touch", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  const auto g = run.feed(200, {down(2, 130, 100)});  // 30 mm > 20 mm
  REQUIRE(types(g) == V{"tap"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1});
  CHECK(run.state() == S::touch);
  CHECK(run.r.tap_pending(0) == false);
}

TEST_CASE("transition tap window -down too soon-> tap, then a new touch", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  CHECK(types(run.feed(99, {down(2, 100, 100)})) == V{"tap"});  // 39 ms < 40 ms
  CHECK(run.state() == S::touch);
}

TEST_CASE("transition second_touch -lift-> done: double_tap", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 110, 100)});
  const auto g = run.feed(260, {up(2, 110, 100)});
  REQUIRE(types(g) == V{"double_tap"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1, 2});
  CHECK(g[0].x_mm == 100);  // the first tap's landing
  CHECK(g[0].t_start_us == 0);
  CHECK(g[0].t_us == 260000);
  CHECK(run.tick(2000).empty());  // and no tap after it
}

TEST_CASE("transition second_touch -lift after tap_max-> the first tap only", "[transition]") {
  Bindings b;
  b.long_press = false;
  Run run(b);
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 100, 100)});
  CHECK(types(run.feed(1100, {up(2, 100, 100)})) == V{"tap"});
}

TEST_CASE("transition second_touch -slop-> drag: the first tap, then drag_begin", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 100, 100)});
  CHECK(types(run.feed(220, {move(2, 110, 100)})) == V{"tap", "drag_begin"});
  CHECK(run.state() == S::drag);
}

TEST_CASE("transition second_touch -long_press_timeout-> the first tap, then long_press", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 100, 100)});
  CHECK(types(run.tick(700)) == V{"tap", "long_press"});
  CHECK(run.state() == S::long_pressed);
}

TEST_CASE("transition second_touch -join-> the first tap, then two_down", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 100, 100)});
  CHECK(types(run.feed(220, {move(2, 100, 100), down(3, 140, 100)})) == V{"tap"});
  CHECK(run.state() == S::two_down);
}

TEST_CASE("transition second_touch -cancel-> the first tap, then cancel", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(60, {up(1, 100, 100)});
  run.feed(200, {down(2, 100, 100)});
  Contact c = up(2, 100, 100);
  c.cancelled = true;
  CHECK(types(run.feed(230, {c})) == V{"tap", "cancel"});
}

// --- drag -----------------------------------------------------------------

TEST_CASE("transition drag -frame-> drag_move with the finger's current position, every frame", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(10, {move(1, 110, 100)});
  for (int i = 2; i <= 6; ++i) {
    const auto g = run.feed(10.0 * i, {move(1, 100 + 10.0 * i, 100 + i)});
    REQUIRE(types(g) == V{"drag_move"});
    CHECK(g[0].x_mm == 100 + 10.0 * i);
    CHECK(g[0].y_mm == 100 + i);
    CHECK(g[0].nx == Approx((100 + 10.0 * i) / table.width_mm));
    CHECK(g[0].x0_mm == 100);
  }
  // A frame listing the unmoved finger still reports it (the daemon's grab
  // follows the finger continuously).
  CHECK(types(run.feed(70, {move(1, 160, 106)})) == V{"drag_move"});
}

TEST_CASE("transition drag -lift-> done: drag_end then flick with the release velocity", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  for (int i = 1; i <= 20; ++i) run.feed(10.0 * i, {move(1, 100 + 5.0 * i, 100)});  // 500 mm/s
  const auto g = run.feed(205, {up(1, 200, 100)});
  REQUIRE(types(g) == V{"drag_end", "flick"});
  CHECK(g[0].vx_mm_s == Approx(500).epsilon(1e-6));
  CHECK(g[0].vy_mm_s == Approx(0).margin(1e-6));
  CHECK(g[1].vx_mm_s == g[0].vx_mm_s);
  CHECK(g[1].vnx_s == Approx(500 / table.width_mm));
  CHECK(g[1].x_mm == 200);
  CHECK(run.state() == std::nullopt);
}

TEST_CASE("transition drag -lift-> done: a finger that stopped gives drag_end at zero velocity, no flick",
          "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  for (int i = 1; i <= 10; ++i) run.feed(10.0 * i, {move(1, 100 + 5.0 * i, 100)});
  for (int i = 11; i <= 30; ++i) run.feed(10.0 * i, {move(1, 150, 100)});  // rests 200 ms
  const auto g = run.feed(305, {up(1, 150, 100)});
  REQUIRE(types(g) == V{"drag_end"});
  CHECK(g[0].vx_mm_s == 0);
  CHECK(g[0].vy_mm_s == 0);
}

TEST_CASE("transition drag -lift-> done: a slow release is drag_end without flick", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  for (int i = 1; i <= 40; ++i) run.feed(10.0 * i, {move(1, 100 + 1.0 * i, 100)});  // 100 mm/s
  const auto g = run.feed(405, {up(1, 140, 100)});
  REQUIRE(types(g) == V{"drag_end"});
  CHECK(g[0].vx_mm_s == Approx(100).epsilon(1e-6));
}

TEST_CASE("transition drag -cancel-> done: cancel, no drag_end", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(10, {move(1, 110, 100)});
  Contact c = up(1, 110, 100);
  c.cancelled = true;
  CHECK(types(run.feed(20, {c})) == V{"cancel"});
}

TEST_CASE("transition drag -join-> drag: never reclassified", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(10, {move(1, 110, 100)});
  CHECK(types(run.feed(20, {move(1, 111, 100), down(2, 140, 100)})) == V{"drag_move"});
  CHECK(run.state() == S::drag);
  run.tick(2000);  // no long press, no hold
  CHECK(run.state() == S::drag);
  CHECK(types(run.feed(2010, {move(1, 111, 100), up(2, 140, 100)})) == V{"drag_move"});
  CHECK(types(run.feed(2020, {up(1, 111, 100)})) == V{"drag_end"});
}

// --- long press -------------------------------------------------------------

TEST_CASE("transition long_pressed -lift-> done: nothing more", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.tick(500);
  CHECK(run.feed(700, {up(1, 100, 100)}).empty());
  CHECK(run.tick(2000).empty());
}

TEST_CASE("transition long_pressed -slop-> long_pressed: moving after a long press is no drag", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.tick(500);
  CHECK(run.feed(520, {move(1, 150, 100)}).empty());
  CHECK(run.state() == S::long_pressed);
}

TEST_CASE("transition long_pressed -cancel-> done: cancel", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.tick(500);
  CHECK(types(run.feed(520, {})) == V{"cancel"});  // lost without an up
}

// --- two contacts on one part -------------------------------------------------

TEST_CASE("transition two_down -hold2_timeout-> hold2: hold2_begin", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  CHECK(run.r.next_deadline() == 210000);
  const auto g = run.tick(210);
  REQUIRE(types(g) == V{"hold2_begin"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1, 2});
  CHECK(g[0].x_mm == 120);
  CHECK(g[0].y_mm == 100);
  CHECK(run.state() == S::hold2);
}

TEST_CASE("transition two_down -slop-> hold2: moving the pair begins the hold at once", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  const auto g = run.feed(50, {move(1, 100, 100), move(2, 146, 100)});
  REQUIRE(types(g) == V{"hold2_begin"});
  CHECK(g[0].x_mm == 123);
  CHECK(types(run.feed(60, {move(1, 100, 100), move(2, 150, 100)})) == V{"hold2_move"});
}

TEST_CASE("transition two_down -lift-> done: nothing", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  CHECK(run.feed(80, {move(1, 100, 100), up(2, 140, 100)}).empty());
  CHECK(run.state() == S::done);
  CHECK(run.tick(2000).empty());
  CHECK(run.feed(2010, {up(1, 100, 100)}).empty());
}

TEST_CASE("transition two_down -cancel-> done: cancel of both", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  Contact c = up(2, 140, 100);
  c.cancelled = true;
  const auto g = run.feed(80, {move(1, 100, 100), c});
  REQUIRE(types(g) == V{"cancel"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1, 2});
}

TEST_CASE("transition hold2 -frame-> hold2_move", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  run.tick(210);
  const auto g = run.feed(220, {move(1, 110, 105), move(2, 150, 105)});
  REQUIRE(types(g) == V{"hold2_move"});
  CHECK(g[0].dx_mm == Approx(10));
  CHECK(g[0].dy_mm == Approx(5));
  CHECK(g[0].rotation_rad == Approx(0).margin(1e-12));
  CHECK(g[0].scale == Approx(1));
}

TEST_CASE("transition hold2 -lift-> done: hold2_end", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  run.tick(210);
  const auto g = run.feed(300, {up(1, 100, 100), move(2, 140, 100)});
  REQUIRE(types(g) == V{"hold2_end"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1, 2});
  // The remaining finger is no new drag.
  CHECK(run.feed(310, {move(2, 200, 100)}).empty());
  CHECK(run.feed(320, {up(2, 200, 100)}).empty());
}

TEST_CASE("transition hold2 -cancel-> done: cancel", "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  run.tick(210);
  Contact c = move(1, 100, 100);
  c.palm = true;  // a finger that turns into a palm is cancelled
  const auto g = run.feed(300, {c, move(2, 140, 100)});
  REQUIRE(types(g) == V{"cancel"});
  CHECK(g[0].contacts == std::vector<std::int32_t>{1, 2});
}

// --- done -------------------------------------------------------------------

TEST_CASE("transition done -last lift-> idle, and a landing beside a done group starts a new one",
          "[transition]") {
  Run run;
  run.feed(0, {down(1, 100, 100)});
  run.feed(30, {move(1, 100, 100), down(2, 140, 100)});
  run.feed(60, {move(1, 100, 100), up(2, 140, 100)});
  REQUIRE(run.state() == S::done);
  run.feed(100, {move(1, 100, 100), down(3, 120, 100)});  // done does not take joins
  CHECK(run.state() == S::touch);
  run.feed(120, {move(1, 100, 100), up(3, 120, 100)});
  run.feed(140, {up(1, 100, 100)});
  CHECK(run.state() == std::nullopt);
  CHECK(types(run.tick(1000)) == V{"tap"});  // contact 3's tap, after its window
}
