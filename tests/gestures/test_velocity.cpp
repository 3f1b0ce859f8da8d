// Velocity estimation against exact ground truth: synthetic flicks with
// 0.3 mm noise at 38-250 Hz, regular and jittered, prompt and delayed
// releases. bench-gestures-velocity prints the same trials' figures.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "gestures/velocity_tracker.h"
#include "tests/gestures/run.h"
#include "tests/gestures/velocity_trials.h"

using namespace fandeck;
using namespace fandeck::synthetic;

TEST_CASE("flick speed within 5 % and direction within 3 degrees, 38-250 Hz, 0.3 mm noise", "[velocity]") {
  const double rate = GENERATE(38.0, 60.0, 90.0, 125.0, 250.0);
  const double jitter = GENERATE(0.0, 0.35);
  const double delay = GENERATE(0.0, 40.0);
  const FlickFigures fig = flick_figures({rate}, {jitter}, {delay}, 3);
  INFO("rate " << rate << " Hz, jitter " << jitter << ", release delay " << delay << " ms: " << fig.trials
               << " flicks, max speed error " << fig.max_speed_error * 100 << " %, rms "
               << fig.rms_speed_error * 100 << " %, max direction error " << fig.max_direction_error_deg
               << " deg, rms " << fig.rms_direction_error_deg << " deg");
  CHECK(fig.missed == 0);
  CHECK(fig.max_speed_error < 0.05);
  CHECK(fig.max_direction_error_deg < 3.0);
}

TEST_CASE("the adaptive fit follows a finger still accelerating at the release better than a line", "[velocity]") {
  RecognizerConfig linear;
  linear.velocity.fit = VelocityConfig::Fit::linear;
  const FlickFigures adaptive = flick_figures({60, 125, 250}, {0.0}, {0.0}, 2, 0.3, {}, 150, 0);
  const FlickFigures line = flick_figures({60, 125, 250}, {0.0}, {0.0}, 2, 0.3, linear, 150, 0);
  INFO("accelerating: adaptive rms " << adaptive.rms_speed_error << ", linear rms " << line.rms_speed_error);
  CHECK(adaptive.rms_speed_error < 0.5 * line.rms_speed_error);
}

TEST_CASE("a finger that stopped before lifting gives zero velocity", "[velocity]") {
  const double rate = GENERATE(38.0, 100.0, 250.0);
  const double noise = GENERATE(0.0, 0.3);
  Finger f;
  f.id = 3;
  f.t_down_ms = 0;
  f.t_lift_ms = 600;
  f.path = move_then_rest({300, 300}, {800, 0}, 0.3);  // 240 mm in 300 ms, then 300 ms still
  Run run;
  run.feed_all(render({f}, {rate, 0.2, noise, 5, table}));
  INFO("rate " << rate << " noise " << noise);
  REQUIRE(!run.all.empty());
  const Gesture& end = run.all.back();
  REQUIRE(to_string(end.type) == "drag_end");
  CHECK(end.vx_mm_s == 0);
  CHECK(end.vy_mm_s == 0);
  CHECK(std::count_if(run.all.begin(), run.all.end(), [](const Gesture& g) { return g.type == GestureType::flick; }) == 0);
  // and while it rested, the live velocity read zero too
  const Gesture& before = run.all[run.all.size() - 2];
  CHECK(to_string(before.type) == "drag_move");
  CHECK(before.vx_mm_s == 0);
}

TEST_CASE("velocity comes from the events' timestamps only: shifting the clock changes nothing", "[velocity]") {
  Finger f;
  f.path = flick({300, 300}, {600, -300});
  f.t_lift_ms = 300;
  const auto frames = render({f}, {75, 0.3, 0.3, 9, table});
  auto shifted = frames;
  for (TouchFrame& fr : shifted) fr.t_us += 1'000'000'000'000;  // 11.6 days later
  Run a, b;
  a.feed_all(frames);
  b.feed_all(shifted);
  REQUIRE(a.all.size() == b.all.size());
  for (std::size_t i = 0; i < a.all.size(); ++i) {
    CHECK(a.all[i].type == b.all[i].type);
    CHECK(a.all[i].vx_mm_s == Approx(b.all[i].vx_mm_s).epsilon(1e-9));
    CHECK(a.all[i].vy_mm_s == Approx(b.all[i].vy_mm_s).epsilon(1e-9));
    CHECK(b.all[i].t_us - a.all[i].t_us == 1'000'000'000'000);
  }
}

TEST_CASE("normalised velocity is the mm velocity over the surface size", "[velocity]") {
  Finger f;
  f.path = flick({300, 300}, {900 * std::cos(0.6), 900 * std::sin(0.6)});
  f.t_lift_ms = 300;
  Run run;
  run.feed_all(render({f}, {100, 0.2, 0.3, 4, table}));
  const Gesture& flick_g = run.all.back();
  REQUIRE(flick_g.type == GestureType::flick);
  CHECK(flick_g.vnx_s == Approx(flick_g.vx_mm_s / table.width_mm).epsilon(1e-6));
  CHECK(flick_g.vny_s == Approx(flick_g.vy_mm_s / table.height_mm).epsilon(1e-6));
}

TEST_CASE("VelocityTracker: exact line, duplicate and backward timestamps, non-finite samples", "[velocity]") {
  VelocityTracker tracker;
  for (int i = 0; i < 10; ++i) tracker.add(i * 10'000, 2.0 * i, -1.0 * i, 0.001 * i, 0.0);
  tracker.add(85'000, 1e9, 1e9, 0, 0);        // older than the newest: ignored
  tracker.add(90'000, 18.0, -9.0, 0.009, 0);  // same instant as the newest: replaces it
  tracker.add(100'000, NAN, 0, 0, 0);         // not finite: ignored
  const Velocity v = tracker.current(100'000);
  CHECK(v.x_mm_s == Approx(200));
  CHECK(v.y_mm_s == Approx(-100));
  CHECK(v.nx_s == Approx(0.1));
  CHECK(tracker.interval_us() == 10'000);
  // No motion reported for longer than the stop gap: at rest.
  CHECK(tracker.current(90'000 + 41'000).x_mm_s == 0);
  CHECK(tracker.at_release(90'000 + 79'000).x_mm_s == Approx(200));
  CHECK(tracker.at_release(90'000 + 81'000).x_mm_s == 0);
}

TEST_CASE("VelocityTracker: the horizon and gaps stretch with the report interval", "[velocity]") {
  // At 38 Hz (26 ms frames) a 100 ms horizon holds 4 samples; the adaptive
  // one holds 8 frames' worth, and a 60 ms gap is not yet "stopped".
  VelocityTracker slow;
  for (int i = 0; i < 20; ++i) slow.add(i * 26'000, 5.0 * i, 0, 0, 0);
  const Velocity v = slow.current(19 * 26'000);
  CHECK(v.samples == 9);  // ages 0..208 ms, within 8 * 26 = 208 ms
  CHECK(v.x_mm_s == Approx(5.0 / 0.026));
  CHECK(slow.current(19 * 26'000 + 60'000).x_mm_s == Approx(5.0 / 0.026));  // 2.5 frames = 65 ms
  CHECK(slow.current(19 * 26'000 + 70'000).x_mm_s == 0);
  VelocityTracker fast;
  for (int i = 0; i < 60; ++i) fast.add(i * 4'000, 1.0 * i, 0, 0, 0);
  CHECK(fast.current(59 * 4'000).samples == 26);  // 100 ms at 250 Hz
}

TEST_CASE("VelocityTracker: noise around a resting finger reads as zero", "[velocity]") {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.3);
  VelocityTracker tracker;
  for (int i = 0; i < 50; ++i) {
    tracker.add(i * 8'000, 100 + noise(rng), 100 + noise(rng), 0, 0);
    if (i > 3) CHECK(tracker.current(i * 8'000).x_mm_s == 0);
  }
}


TEST_CASE("a flick while the report rate drops as a second finger lands (134 -> 88 Hz)", "[velocity]") {
  // EP0430M09 in the notes: 7.4 ms frames with one finger, 11.4 ms with more.
  const Point v{-700, 450};
  const auto path = flick({700, 200}, v, 0.06);
  std::mt19937 rng(21);
  std::normal_distribution<double> noise(0, 0.3);
  Run run({}, [](const Contact& c) { return c.x_mm < 900 ? 0 : 1; }, {});
  double t = 0;
  bool second = false;
  std::vector<Gesture> flicks;
  for (int i = 0; t <= 300; ++i) {
    const Point p = path(t / 1000);
    std::vector<Contact> contacts{contact(1, i == 0 ? ContactState::down : ContactState::move, p.x + noise(rng),
                                          p.y + noise(rng))};
    if (t >= 150) {
      contacts.push_back(contact(2, second ? ContactState::move : ContactState::down, 1000 + noise(rng), 500));
      second = true;
    }
    run.feed(t, contacts);
    t += second ? 11.4 : 7.4;
  }
  for (const Gesture& g : run.feed(t, {up(1, 0, 0), move(2, 1000, 500)}))
    if (g.type == GestureType::flick) flicks.push_back(g);
  REQUIRE(flicks.size() == 1);
  const double speed = std::hypot(v.x, v.y);
  CHECK(std::hypot(flicks[0].vx_mm_s, flicks[0].vy_mm_s) == Approx(speed).epsilon(0.05));
  const double angle = std::atan2(flicks[0].vy_mm_s, flicks[0].vx_mm_s) - std::atan2(v.y, v.x);
  CHECK(std::fabs(std::remainder(angle, 2 * std::numbers::pi)) < 3 * std::numbers::pi / 180);
}
