// Recogniser behaviour on synthetic streams with exact ground truth: taps
// and double taps at known places and times, limits just inside and just
// outside, holds, several groups at once, palms, cancels, many contacts and
// bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "tests/gestures/run.h"

using namespace fandeck;
using namespace fandeck::synthetic;
using V = std::vector<std::string>;

namespace {

// Parts are 100 mm wide columns: part = x / 100.
int column(const Contact& c) { return static_cast<int>(std::floor(c.x_mm / 100)); }

// A finger resting at (x, y) from t_down to t_up, sampled every 10 ms.
Finger tap_finger(std::int32_t id, double x, double y, double t_down, double t_up) {
  Finger f;
  f.id = id;
  f.t_down_ms = t_down;
  f.t_lift_ms = t_up;
  f.path = still({x, y});
  return f;
}

std::vector<Gesture> of_type(const std::vector<Gesture>& all, GestureType type) {
  std::vector<Gesture> out;
  for (const Gesture& g : all)
    if (g.type == type) out.push_back(g);
  return out;
}

}  // namespace

TEST_CASE("to_string gives the CLI names", "[gestures]") {
  CHECK(to_string(GestureType::tap) == "tap");
  CHECK(to_string(GestureType::double_tap) == "double_tap");
  CHECK(to_string(GestureType::long_press) == "long_press");
  CHECK(to_string(GestureType::drag_begin) == "drag_begin");
  CHECK(to_string(GestureType::drag_move) == "drag_move");
  CHECK(to_string(GestureType::drag_end) == "drag_end");
  CHECK(to_string(GestureType::flick) == "flick");
  CHECK(to_string(GestureType::hold2_begin) == "hold2_begin");
  CHECK(to_string(GestureType::hold2_move) == "hold2_move");
  CHECK(to_string(GestureType::hold2_end) == "hold2_end");
  CHECK(to_string(GestureType::cancel) == "cancel");
}

TEST_CASE("taps at known positions and times, with 0.3 mm noise at 60 Hz", "[gestures]") {
  const std::vector<Finger> fingers{tap_finger(1, 150, 200, 0, 90), tap_finger(2, 420, 310, 1000, 1120),
                                    tap_finger(3, 800, 600, 2500, 2570)};
  Run run({}, column, binds(all_but_double()));
  run.feed_all(render(fingers, {60, 0, 0.3, 11, table}));
  const auto taps = of_type(run.all, GestureType::tap);
  REQUIRE(run.types() == V{"tap", "tap", "tap"});
  const double want[3][3] = {{150, 200, 1}, {420, 310, 4}, {800, 600, 8}};
  for (int i = 0; i < 3; ++i) {
    CHECK(taps[i].x_mm == Approx(want[i][0]).margin(1.5));  // one noisy sample: < 5 sigma
    CHECK(taps[i].y_mm == Approx(want[i][1]).margin(1.5));
    CHECK(taps[i].part == static_cast<int>(want[i][2]));
    CHECK(taps[i].nx == Approx(taps[i].x_mm / table.width_mm));
    // reported at the first frame at or after the lift (60 Hz: within 16.7 ms)
    const double lift = fingers[static_cast<std::size_t>(i)].t_lift_ms;
    CHECK(taps[i].t_us >= lift * 1000);
    CHECK(taps[i].t_us <= (lift + 16.7) * 1000);
  }
}

TEST_CASE("double tap limits: interval, minimum gap and distance, just inside and just outside", "[gestures]") {
  struct Case {
    double gap_ms, distance_mm;
    bool is_double;
  };
  const Case c = GENERATE(Case{300, 0, true}, Case{301, 0, false}, Case{40, 0, true}, Case{39, 0, false},
                          Case{150, 19.9, true}, Case{150, 20.1, false});
  INFO("gap " << c.gap_ms << " ms, distance " << c.distance_mm << " mm");
  Run run;
  run.feed(0, {down(1, 500, 300)});
  run.feed(70, {up(1, 500, 300)});
  run.feed(70 + c.gap_ms, {down(2, 500 + c.distance_mm * 0.6, 300 + c.distance_mm * 0.8)});
  run.feed(130 + c.gap_ms, {up(2, 500 + c.distance_mm * 0.6, 300 + c.distance_mm * 0.8)});
  run.tick(5000);
  if (c.is_double)
    CHECK(run.types() == V{"double_tap"});
  else
    CHECK(run.types() == V{"tap", "tap"});
}

TEST_CASE("taps are immediate where no double tap is bound and wait only where one is", "[gestures]") {
  // Part 1 binds double tap, part 2 does not.
  auto bindings = [](int part) {
    Bindings b;
    b.double_tap = part == 1;
    return b;
  };
  Run run({}, column, bindings);
  run.feed(0, {down(1, 150, 100), down(2, 250, 100)});
  const auto at_lift = run.feed(60, {up(1, 150, 100), up(2, 250, 100)});
  REQUIRE(types(at_lift) == V{"tap"});
  CHECK(at_lift[0].part == 2);
  const auto later = run.tick(361);
  REQUIRE(types(later) == V{"tap"});
  CHECK(later[0].part == 1);
}

TEST_CASE("a part that binds double tap but not tap reports only double taps", "[gestures]") {
  Bindings b;
  b.tap = false;
  Run run(b);
  run.feed(0, {down(1, 100, 100)});
  run.feed(50, {up(1, 100, 100)});
  run.tick(1000);
  CHECK(run.all.empty());
  run.feed(2000, {down(1, 100, 100)});
  run.feed(2050, {up(1, 100, 100)});
  run.feed(2150, {down(2, 100, 100)});
  run.feed(2200, {up(2, 100, 100)});
  CHECK(run.types() == V{"double_tap"});
}

TEST_CASE("a hold that moves a little stays a long press; one that moves a lot is a drag", "[gestures]") {
  const double travel = GENERATE(3.0, 5.0);
  Finger f;
  f.t_lift_ms = 900;
  f.path = [travel](double t) { return Point{400 + travel * std::min(t / 0.3, 1.0), 300}; };
  Run run;
  run.feed_all(render({f}, {120, 0.2, 0, 2, table}));
  run.tick(3000);
  INFO("travel " << travel << " mm");
  if (travel < 4) {
    CHECK(run.types() == V{"long_press"});
  } else {
    const auto t = run.types();
    REQUIRE(t.size() >= 3);
    CHECK(t.front() == "drag_begin");
    CHECK(t.back() == "drag_end");
    CHECK(of_type(run.all, GestureType::long_press).empty());
  }
}

TEST_CASE("a two-finger hold that moves a little begins on time; its translation is exact", "[gestures]") {
  Run run;
  run.feed(0, {down(1, 500, 300)});
  run.feed(20, {move(1, 500, 300), down(2, 560, 300)});
  run.feed(100, {move(1, 501, 301), move(2, 561, 300)});  // within the slop
  CHECK(run.all.empty());
  run.feed(200, {move(1, 501, 301), move(2, 561, 300)});
  // the timeout falls at this frame: begin, then the frame's own move
  REQUIRE(run.types() == V{"hold2_begin", "hold2_move"});
  CHECK(run.all[1].dx_mm == 0);
  CHECK(run.all[0].t_us == 200000);
  CHECK(run.all[0].x_mm == 531);
  CHECK(run.all[0].y_mm == 300.5);
  const auto g = run.feed(210, {move(1, 511, 306), move(2, 571, 305)});
  REQUIRE(types(g) == V{"hold2_move"});
  CHECK(g[0].dx_mm == Approx(10));
  CHECK(g[0].dy_mm == Approx(5));
  CHECK(g[0].dnx == Approx(10 / table.width_mm));
  CHECK(g[0].dny == Approx(5 / table.height_mm));
  CHECK(g[0].rotation_rad == Approx(0).margin(1e-12));  // the pair kept its angle since the begin
}

TEST_CASE("a two-finger hold that turns a lot: rotation accumulates past half a turn", "[gestures]") {
  // The pair turns 270 degrees about (600, 300) in 54 steps, radius 50 mm.
  Run run;
  run.feed(0, {down(1, 550, 300), down(2, 650, 300)});
  run.tick(180);
  REQUIRE(run.types() == V{"hold2_begin"});
  Gesture last;
  for (int i = 1; i <= 54; ++i) {
    const double a = i * (1.5 * std::numbers::pi / 54);
    const auto g = run.feed(180 + 10.0 * i, {move(1, 600 - 50 * std::cos(a), 300 - 50 * std::sin(a)),
                                            move(2, 600 + 50 * std::cos(a), 300 + 50 * std::sin(a))});
    REQUIRE(types(g) == V{"hold2_move"});
    last = g[0];
  }
  CHECK(last.rotation_rad == Approx(1.5 * std::numbers::pi));  // not -pi/2
  CHECK(last.dx_mm == Approx(0).margin(1e-9));
  CHECK(last.scale == Approx(1));
  const auto end = run.feed(800, {up(1, 600, 350), up(2, 600, 250)});
  REQUIRE(types(end) == V{"hold2_end"});
  CHECK(end[0].rotation_rad == Approx(1.5 * std::numbers::pi));
}

TEST_CASE("several groups at once: a drag, a tap, a double tap and a hold on different parts", "[gestures]") {
  Run run({}, column, {});
  // part 1: drag; part 3: double tap; part 5: two-finger hold; part 7: tap
  run.feed(0, {down(1, 150, 300), down(3, 350, 300), down(5, 550, 300), down(6, 570, 300), down(7, 750, 300)});
  run.feed(20, {move(1, 160, 300), move(3, 350, 300), move(5, 550, 300), move(6, 570, 300), move(7, 750, 300)});
  run.feed(60, {move(1, 170, 300), up(3, 350, 300), move(5, 550, 300), move(6, 570, 300), up(7, 750, 300)});
  run.feed(150, {move(1, 180, 300), down(4, 352, 301), move(5, 550, 300), move(6, 570, 300)});
  run.feed(200, {move(1, 190, 300), up(4, 352, 301), move(5, 550, 300), move(6, 570, 300)});
  run.feed(400, {up(1, 190, 300), move(5, 550, 300), move(6, 570, 300)});
  run.feed(500, {up(5, 550, 300), up(6, 570, 300)});
  run.tick(1000);
  std::vector<std::pair<std::string, int>> seq;
  for (const Gesture& g : run.all) seq.emplace_back(to_string(g.type), g.part);
  using P = std::pair<std::string, int>;
  std::string text;
  for (const auto& [type, part] : seq) text += type + ":" + std::to_string(part) + " ";
  INFO(text);
  // Within a frame: due timeouts first, then lifts and landings in contact
  // order, then each group's per-frame report in the order the groups began.
  CHECK(seq == std::vector<P>{{"drag_begin", 1}, {"drag_move", 1},  {"drag_move", 1},  {"hold2_begin", 5},
                              {"double_tap", 3}, {"drag_move", 1},  {"hold2_move", 5}, {"tap", 7},
                              {"drag_end", 1},   {"hold2_move", 5}, {"hold2_end", 5}});
}

TEST_CASE("palms are ignored: never a gesture, never a group member", "[gestures]") {
  Run run;
  Contact palm = down(9, 200, 200);
  palm.palm = true;
  run.feed(0, {palm, down(1, 100, 100)});
  palm.state = ContactState::move;
  run.feed(50, {palm, move(1, 100, 100)});  // the palm does not make a two-finger hold
  CHECK(run.state() == GroupState::touch);
  run.feed(100, {palm, up(1, 100, 100)});
  palm.palm = false;  // the flag flickers off: still the same palm
  run.feed(120, {palm});
  CHECK(run.r.tracked_contacts() == 0);
  palm.state = ContactState::up;
  run.feed(150, {palm});
  // the id is free again after its lift
  run.feed(2000, {down(9, 500, 500)});
  CHECK(run.r.tracked_contacts() == 1);
  run.feed(2050, {up(9, 500, 500)});
  run.tick(3000);
  CHECK(run.types() == V{"tap", "tap"});
  CHECK(run.r.tracked_contacts() == 0);
}

TEST_CASE("cancelled and lost contacts produce cancel and leave nothing stuck", "[gestures]") {
  Run run({}, column, {});
  run.feed(0, {down(1, 150, 100), down(2, 250, 100)});
  run.feed(20, {move(1, 170, 100), move(2, 250, 100)});  // 1 drags
  Contact c = up(1, 170, 100);
  c.cancelled = true;
  run.feed(40, {c, move(2, 250, 100)});
  run.feed(60, {});  // 2 vanishes without an up (SYN_DROPPED, a bad trace)
  CHECK(run.types() == V{"drag_begin", "cancel", "cancel"});
  CHECK(run.r.tracked_contacts() == 0);
  CHECK(run.r.next_deadline() == std::nullopt);
  // the parts work again afterwards
  run.feed(100, {down(1, 150, 100)});
  run.feed(150, {up(1, 150, 100)});
  run.tick(1000);
  CHECK(run.types().back() == "tap");
}

TEST_CASE("more than ten contacts: twelve simultaneous taps on twelve parts, and twelve on one", "[gestures]") {
  Run many({}, column, binds(all_but_double()));
  std::vector<Contact> downs, ups;
  for (int i = 0; i < 12; ++i) {
    downs.push_back(down(i + 1, 50 + 100.0 * i, 300));
    ups.push_back(up(i + 1, 50 + 100.0 * i, 300));
  }
  many.feed(0, downs);
  CHECK(many.r.tracked_contacts() == 12);
  const auto taps = many.feed(80, ups);
  REQUIRE(taps.size() == 12);
  for (int i = 0; i < 12; ++i) CHECK(taps[static_cast<std::size_t>(i)].part == i);

  // Twelve on one part: the first two are the hold, the rest passengers.
  Run one;
  std::vector<Contact> all_down;
  for (int i = 0; i < 12; ++i) all_down.push_back(down(i + 1, 100 + 10.0 * i, 300));
  one.feed(0, all_down);
  one.tick(200);
  CHECK(one.types() == V{"hold2_begin"});
  CHECK(one.all[0].contacts == std::vector<std::int32_t>{1, 2});
  one.feed(300, {});
  CHECK(one.types() == V{"hold2_begin", "cancel"});
  CHECK(one.r.tracked_contacts() == 0);
}

TEST_CASE("bad input never crashes or sticks", "[gestures]") {
  Run run({}, column, {});
  run.feed(0, {down(1, 100, 100), down(1, 300, 300)});  // duplicated id: the first wins
  run.feed(-50, {move(1, 100, 100)});                    // time goes backwards: held at 0
  Contact nan = move(1, NAN, 100);
  run.feed(10, {nan});                        // a non-finite position is skipped
  run.feed(20, {up(77, 5, 5), move(1, 100, 100)});  // an up for a contact never seen
  run.feed(30, {move(5, 400, 400), move(1, 100, 100)});  // a move for a new id lands it
  CHECK(run.r.tracked_contacts() == 2);
  run.feed(60, {up(1, 100, 100), up(5, 400, 400)});
  run.tick(1000);
  REQUIRE(run.types() == V{"tap", "tap"});
  CHECK(run.all[0].x_mm == 100);

  // A thousand contacts at once, then all gone.
  std::vector<Contact> crowd;
  for (int i = 0; i < 1000; ++i) crowd.push_back(down(1000 + i, i % 1200, (i * 7) % 680));
  Run big({}, column, {});
  big.feed(0, crowd);
  big.feed(10, {});
  CHECK(big.r.tracked_contacts() == 0);
  CHECK(big.r.next_deadline() == std::nullopt);
}

TEST_CASE("output does not depend on how often tick is called", "[gestures]") {
  auto script = [](Run& run, bool ticks) {
    run.feed(0, {down(1, 100, 100)});
    run.feed(60, {up(1, 100, 100)});
    run.feed(1000, {down(2, 300, 100)});
    if (ticks)
      for (int t = 1001; t < 1700; t += 7) run.tick(t);
    run.feed(1700, {up(2, 300, 100)});
    run.feed(3000, {down(3, 300, 100)});
  };
  Run a, b;
  script(a, false);
  script(b, true);
  REQUIRE(a.types() == b.types());
  CHECK(a.types() == V{"tap", "long_press"});
  for (std::size_t i = 0; i < a.all.size(); ++i) CHECK(a.all[i].t_us == b.all[i].t_us);
}

TEST_CASE("check names every unusable setting and passes the defaults", "[gestures]") {
  CHECK(check(RecognizerConfig{}).empty());
  RecognizerConfig bad;
  bad.touch_slop_mm = -1;
  bad.long_press_ms = -5;
  bad.velocity.rest_radius_mm = NAN;
  bad.min_flick_mm_s = 5000;
  const auto errors = check(bad);
  REQUIRE(errors.size() == 4);
  CHECK(errors[0] == "touch_slop_mm must be a number > 0");
  CHECK(errors[1] == "long_press_ms must be 0 to 3600000 ms");
  CHECK(errors[2] == "min_flick_mm_s must not exceed max_flick_mm_s");
  CHECK(errors[3] == "velocity.rest_radius_mm must be a number > 0");
  // and even a wild config does not crash the recogniser
  bad.double_tap_ms = std::numeric_limits<std::int64_t>::max();
  Run run(bad);
  run.feed(0, {down(1, 100, 100)});
  run.feed(TouchFrame{std::numeric_limits<std::int64_t>::max(), {move(1, 100, 100)}});
  run.feed(TouchFrame{std::numeric_limits<std::int64_t>::min(), {up(1, 100, 100)}});
  run.r.tick(std::numeric_limits<std::int64_t>::max());
  CHECK(run.r.tracked_contacts() == 0);
}

TEST_CASE("contacts_on counts the contacts down on a part", "[gestures]") {
  Run run({}, column, {});
  run.feed(0, {down(1, 150, 100), down(2, 160, 100), down(3, 250, 100)});
  CHECK(run.r.contacts_on(1) == 2);
  CHECK(run.r.contacts_on(2) == 1);
  CHECK(run.r.contacts_on(5) == 0);
  run.feed(10, {up(1, 150, 100), move(2, 160, 100), move(3, 250, 100)});
  CHECK(run.r.contacts_on(1) == 1);
}

TEST_CASE("random frames: no crash, and nothing stuck once the surface is empty", "[gestures]") {
  std::mt19937 rng(GENERATE(1u, 2u, 3u, 4u));
  std::uniform_int_distribution<int> id(0, 24), count(0, 14), pick(0, 9);
  std::uniform_real_distribution<double> pos(-50, 1300), dt(-5, 40);
  Run run({}, column, [](int part) {
    Bindings b;
    b.double_tap = part % 2 == 0;
    b.hold2 = part % 3 != 0;
    return b;
  });
  double t = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<Contact> contacts;
    const int n = count(rng);
    for (int k = 0; k < n; ++k) {
      const int r = pick(rng);
      Contact c = contact(id(rng), r < 2 ? ContactState::down : r < 8 ? ContactState::move : ContactState::up,
                          pos(rng), pos(rng) / 2);
      c.palm = pick(rng) == 0;
      c.cancelled = pick(rng) == 0;
      if (pick(rng) == 0) c.x_mm = NAN;
      contacts.push_back(c);
    }
    t += dt(rng);
    run.feed(t, contacts);
    if (pick(rng) == 0) run.tick(t + 5);
  }
  run.feed(t + 10, {});
  run.tick(t + 10'000);
  CHECK(run.r.tracked_contacts() == 0);
  CHECK(run.r.next_deadline() == std::nullopt);
  for (int part = -1; part < 14; ++part) CHECK(run.state(part) == std::nullopt);
  for (const Gesture& g : run.all) {
    CHECK(std::isfinite(g.x_mm));
    CHECK(std::isfinite(g.vx_mm_s));
    CHECK(!g.contacts.empty());
  }
}
