// Scenario tests of the fan deck, driven through the intent API with
// simulated fingers (timestamps in microseconds, one event per step).
#include <catch2/catch.hpp>

#include <random>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"
#include "tests/physics/fan_table.h"

using namespace fandeck;
using namespace fandeck::fan_test;


TEST_CASE("fan 0: the default fan is 1 cover, 12 categories x 8 sub-blades, at rest", "[fan]") {
  Table tb;
  FanSnapshot s = tb.fan.snapshot();
  REQUIRE(s.blades.size() == 12);
  CHECK(s.blades[0].children.size() == 8);
  CHECK(s.cover.id == -1);
  CHECK(s.blades[4].label == "Teals");
  CHECK(s.blades[4].children[2].label == "Lagoon");
  CHECK(s.open == 1);
  tb.run(1.0);
  CHECK(tb.fan.at_rest());
  CHECK(tb.fan.hit_test(tb.on({Part::Kind::cover}, 0.8f)) == Part{Part::Kind::cover});
  CHECK(tb.fan.hit_test(tb.on({Part::Kind::blade, 7}, 0.9f)) == Part{Part::Kind::blade, 7});
  CHECK(tb.fan.hit_test({5, 5}).kind == Part::Kind::none);
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 7}, tb.on({Part::Kind::blade, 7}, 0.9f), tb.t));
  CHECK_FALSE(tb.fan.at_rest());  // a finger is down
}

TEST_CASE("fan 1: blades rotate about the ring; moving the fan jiggles them, then they settle", "[fan]") {
  Table tb;
  const glm::vec2 c = tb.ring();
  const float a0 = tb.fan.angle({Part::Kind::blade, 5});
  tb.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, 270, a0 + deg(4) * u); }, 0.25);
  CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::blade, 5}), a0)) == Approx(4).margin(0.5));
  CHECK(glm::length(tb.x(tb.fan.particles({Part::Kind::blade, 5})[0]) - c) < 1);  // still on the ring
  tb.run(2);
  std::vector<float> grouped;  // blade 5 leafed 4 degrees on: the user's grouping
  for (int i = 0; i < 12; ++i) grouped.push_back(to_deg(tb.rel(i)));
  CHECK(grouped[5] == Approx(16).margin(0.5));
  CHECK(grouped[6] == Approx(8).margin(0.5));
  // Move the whole fan by its cover, gripped near the rivet, fast: blades lag
  // (jiggle) and settle back.
  const glm::vec2 start = tb.on({Part::Kind::cover}, 0.15f);
  const glm::vec2 out = glm::normalize(start - c);
  float jiggle = 0;
  REQUIRE(tb.fan.finger_begin(2, {Part::Kind::cover}, start, tb.t));
  for (int k = 1; k <= 30; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(2, start + 8.0f * k * out, tb.t);
    for (int i = 1; i < 12; ++i) jiggle = std::max(jiggle, std::fabs(to_deg(tb.rel(i)) - grouped[i]));
  }
  for (int k = 0; k < 60; ++k) {  // hold still while the fan catches up
    tb.t += kStep;
    tb.fan.finger_move(2, start + 240.0f * out, tb.t);
    for (int i = 1; i < 12; ++i) jiggle = std::max(jiggle, std::fabs(to_deg(tb.rel(i)) - grouped[i]));
  }
  tb.fan.finger_end(2, start + 240.0f * out, {0, 0}, tb.t);
  CHECK(jiggle > 0.5f);
  tb.run(3);
  for (int i = 1; i < 12; ++i) CHECK(to_deg(tb.rel(i)) == Approx(grouped[i]).margin(0.3));  // kept
  CHECK(glm::length(tb.ring() - c) > 150);
  // Sub-blades hinge on their blade and bloom about it alike.
  tb.fan.tap({Part::Kind::blade, 2}, tb.t);
  tb.run(1.5);
  const Part blade2{Part::Kind::blade, 2};
  const float sub0 = wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 2, 0}), tb.fan.angle(blade2));
  CHECK(to_deg(sub0) == Approx(tb.fan.params().sub_first_deg).margin(0.5));  // clear of its blade
  // Hinged where a folded sub-blade's tip meets its blade's tip.
  const FanParams& p = tb.fan.params();
  const auto hinge = tb.fan.particles({Part::Kind::sub_blade, 2, 3})[0];
  CHECK(glm::length(tb.x(hinge) - tb.on(blade2, (p.blade_length - p.sub_length - 2) / p.blade_length)) < 0.5f);
}

TEST_CASE("fan 2: a blade never passes its neighbours, the last never passes the first", "[fan]") {
  Table tb;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 11);
  std::uniform_real_distribution<float> swing(-40, 40);
  const glm::vec2 c = tb.ring();
  int violations = 0;
  for (int d = 0; d < 300; ++d) {
    const int b = pick(rng);
    const float a0 = tb.fan.angle({Part::Kind::blade, b}), da = deg(swing(rng));
    const glm::vec2 grab = tb.on({Part::Kind::blade, b}, 0.9f);
    REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, b}, grab, tb.t));
    for (int k = 1; k <= 30; ++k) {  // up to 40 degrees in 0.25 s: ~750 px/s at the tip
      tb.t += kStep;
      tb.fan.finger_move(1, around(c, glm::length(grab - c), a0 + da * k / 30), tb.t);
      for (int i = 1; i < 12; ++i) {
        violations += tb.rel(i) < deg(-0.5f);
      }
    }
    tb.fan.finger_end(1, around(c, glm::length(grab - c), a0 + da), {0, 0}, tb.t);
  }
  CHECK(violations == 0);
  // Push the first blade a full turn clockwise: the others are pushed round
  // ahead of it, and the last never laps the cover.
  tb.run(2);
  const float a0 = tb.fan.angle({Part::Kind::blade, 0});
  float span_max = 0;
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 0}, tb.on({Part::Kind::blade, 0}, 0.9f), tb.t));
  for (int k = 1; k <= 480; ++k) {  // 180 degrees a second
    tb.t += kStep;
    tb.fan.finger_move(1, around(c, 270, a0 + deg(0.75f) * k), tb.t);
    float span = 0;
    for (int i = 0; i < 12; ++i) {
      // The first blade may be over half a turn from the cover (the others
      // are ahead of it): its gap is measured the whole way round.
      const float gap = i == 0 && tb.rel(0) < deg(-0.5f) ? tb.rel(0) + kTwoPi : tb.rel(i);
      REQUIRE(gap >= deg(-0.5f));
      span += gap;
    }
    span_max = std::max(span_max, span);
  }
  CHECK(to_deg(span_max) < 360 - 5);
}

TEST_CASE("fan 3: tap the cover to close and open; tap a blade to bloom and fold", "[fan]") {
  Table tb;
  tb.fan.tap({Part::Kind::cover}, tb.t);
  tb.run(1.5);
  CHECK(tb.fan.open() < 0.02f);
  for (int i = 0; i < 12; ++i) CHECK(to_deg(tb.rel(i)) < 1.0f);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  tb.run(2);
  CHECK(tb.fan.open() > 0.98f);
  for (int i = 0; i < 12; ++i) CHECK(to_deg(tb.rel(i)) >= 6 - 0.2f);
  tb.fan.tap({Part::Kind::blade, 4}, tb.t);
  tb.run(1.5);
  CHECK(tb.fan.expanded(4));
  CHECK(tb.fan.snapshot().blades[4].expanded);
  auto sub_rel = [&](int j) {
    const Part prev = j == 0 ? Part{Part::Kind::blade, 4} : Part{Part::Kind::sub_blade, 4, j - 1};
    return to_deg(wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 4, j}), tb.fan.angle(prev)));
  };
  for (int j = 0; j < 8; ++j) CHECK(sub_rel(j) >= 4 - 0.2f);
  tb.fan.tap({Part::Kind::blade, 4}, tb.t);
  tb.run(1.5);
  CHECK_FALSE(tb.fan.expanded(4));
  for (int j = 0; j < 8; ++j) CHECK(sub_rel(j) < 1.0f);
}

TEST_CASE("fan 4: turning the cover toward the blades closes, away opens; release drifts", "[fan]") {
  Table tb;
  const glm::vec2 c = tb.ring();
  const float a0 = tb.fan.angle({Part::Kind::cover});
  // Toward the first blade (clockwise) by 8 of its 12 degrees: open drops.
  tb.drag(1, {Part::Kind::cover}, [&](float u) { return around(c, 240, a0 + deg(8) * u); }, 0.5, {0, 0}, false);
  const float mid = tb.fan.open();
  CHECK(mid < 0.6f);
  CHECK(mid > 0.1f);
  tb.drag(2, {Part::Kind::cover}, [&](float) { return tb.on({Part::Kind::cover}, 0.8f); }, 0.0, {0, 0}, false);
  tb.fan.finger_end(2, tb.on({Part::Kind::cover}, 0.8f), {0, 0}, tb.t);
  tb.t += kStep;
  tb.fan.finger_end(1, around(c, 240, a0 + deg(8)), {0, 0}, tb.t);
  tb.run(1.5);
  CHECK(tb.fan.open() == Approx(mid < 0.5f ? 0 : 1).margin(0.02));
  // From closed, turning the cover away (counter-clockwise) opens; past half it drifts open.
  const float a1 = tb.fan.angle({Part::Kind::cover});
  tb.drag(1, {Part::Kind::cover}, [&](float u) { return around(tb.ring(), 240, a1 - deg(14) * u); }, 0.5);
  CHECK(tb.fan.open() > 0.5f);
  tb.run(2);
  CHECK(tb.fan.open() > 0.98f);
}

TEST_CASE("fan 5: the heavy cover: leafing barely moves the ring, dragging the cover moves all", "[fan]") {
  Table tb;
  const glm::vec2 c = tb.ring();
  const glm::vec2 tip0 = tb.on({Part::Kind::blade, 6}, 1.0f);
  const float a0 = tb.fan.angle({Part::Kind::blade, 6});
  float worst = 0;
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 6}, tb.on({Part::Kind::blade, 6}, 0.9f), tb.t));
  for (int k = 1; k <= 40; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(1, around(c, 270, a0 + deg(0.6f) * k), tb.t);
    const float tip_moved = glm::length(tb.on({Part::Kind::blade, 6}, 1.0f) - tip0);
    if (tip_moved > 10) worst = std::max(worst, glm::length(tb.ring() - c) / tip_moved);
  }
  CHECK(worst <= 0.05f);
  tb.fan.finger_end(1, around(c, 270, a0 + deg(24)), {0, 0}, tb.t);
  tb.run(1);
  const glm::vec2 from = tb.on({Part::Kind::cover}, 0.15f);  // near the rivet: the whole fan comes
  tb.drag(2, {Part::Kind::cover}, [&](float u) { return from + u * glm::vec2{-200, 60}; }, 0.8);
  tb.run(1.5);
  CHECK(glm::length(tb.ring() - (c + glm::vec2{-200, 60})) < 40);
  for (int i = 0; i < 12; ++i)
    CHECK(glm::length(tb.x(tb.fan.particles({Part::Kind::blade, i})[0]) - tb.ring()) < 1);
}

TEST_CASE("fan 6: detach by pulling while holding the cover; re-attach near the ring or by a lucky shot",
          "[fan]") {
  Table tb;
  const glm::vec2 c = tb.ring();
  const Part six{Part::Kind::blade, 6};
  // Without a finger on the cover, a pull does not tear the blade off.
  const glm::vec2 g = tb.on(six, 0.9f), out = glm::normalize(g - c);
  tb.drag(1, six, [&](float u) { return g + 250 * u * out; }, 0.4);
  tb.run(1);
  CHECK(tb.fan.attached(6));
  REQUIRE(tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t));
  const glm::vec2 ring_before = tb.ring();
  tb.drag(1, six, [&](float u) { return g + 400 * u * out; }, 0.4, {0, 0}, false);
  CHECK_FALSE(tb.fan.attached(6));
  CHECK_FALSE(tb.fan.snapshot().blades[6].attached);
  CHECK(glm::length(tb.ring() - ring_before) > 0.2f);  // the fan flinched
  // It moves freely: carry it far away (on the screen).
  const glm::vec2 held = g + 400.0f * out, far{1000, 300};
  for (int k = 1; k <= 40; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(1, held + (far - held) * (k / 40.0f), tb.t);
  }
  CHECK(glm::length(tb.x(tb.fan.particles(six)[0]) - c) > 300);
  // Let go there, it stays; taken again by its rivet end and brought near
  // the ring, it slots in while the finger is still down.
  tb.fan.finger_end(1, far, {0, 0}, tb.t);
  tb.run(0.5);
  REQUIRE_FALSE(tb.fan.attached(6));
  const glm::vec2 grip = tb.on(six, 0.1f);
  REQUIRE(tb.fan.hit_test(grip) == six);
  REQUIRE(tb.fan.finger_begin(2, six, grip, tb.t));
  bool during = false;
  for (int k = 1; k <= 150 && !during; ++k) {  // over 0.75 s, then held there
    tb.t += kStep;
    tb.fan.finger_move(2, grip + (c + glm::vec2{0, -30} - grip) * (std::min(k, 90) / 90.0f), tb.t);
    during = tb.fan.attached(6);
  }
  CHECK(during);
  tb.run(0.6);
  tb.fan.finger_end(2, c, {0, 0}, tb.t);
  CHECK(tb.fan.attached(6));
  CHECK(glm::length(tb.x(tb.fan.particles(six)[0]) - tb.ring()) < 1);
  CHECK(tb.rel(6) > deg(2));
  CHECK(tb.rel(7) > deg(2));
  // Lucky shot: detach, carry off, flick toward the fan inside the cone, at any aim in it.
  for (float aim : {-15.0f, 0.0f, 35.0f, 60.0f, -60.0f}) {
    const glm::vec2 start = tb.on(six, 0.9f), dir = glm::normalize(start - tb.ring());
    tb.drag(1, six, [&](float u) { return start + 500 * u * dir; }, 0.5, {0, 0}, false);
    REQUIRE_FALSE(tb.fan.attached(6));
    const glm::vec2 hinge = tb.x(tb.fan.particles(six)[0]);
    const float toward = direction_angle(tb.ring() - hinge) + deg(aim);
    tb.t += kStep;
    tb.fan.finger_end(1, tb.on(six, 0.9f), 1500.0f * unit_at(toward), tb.t);
    tb.run(1.2);
    INFO("aim " << aim);
    if (std::fabs(aim) <= 35) {
      CHECK(tb.fan.attached(6));
      CHECK(glm::length(tb.x(tb.fan.particles(six)[0]) - tb.ring()) < 1);
      CHECK(tb.rel(6) > deg(2));  // at its slot, between 5 and 7
      CHECK(tb.rel(7) > deg(2));
    } else {
      CHECK_FALSE(tb.fan.attached(6));
      // fetch it back for the next throw
      REQUIRE(tb.fan.finger_begin(1, six, tb.on(six, 0.9f), tb.t));
      glm::vec2 at = tb.on(six, 0.9f);
      for (int k = 1; k <= 300; ++k) {  // carry it back over the ring
        tb.t += kStep;
        at += std::min(1.0f, 8 / std::max(glm::length(tb.ring() - at), 1.0f)) * (tb.ring() - at);
        tb.fan.finger_move(1, at, tb.t);
      }
      tb.fan.finger_end(1, at, {0, 0}, tb.t);
      tb.run(0.6);
      REQUIRE(tb.fan.attached(6));
    }
  }
  tb.fan.finger_end(9, tb.on({Part::Kind::cover}, 0.5f), {0, 0}, tb.t);
}

namespace {
// Two fingers on the cover turn it 40 degrees about the ring; returns the
// worst and the final change of blade angles relative to the cover.
std::pair<float, float> turn_locked(float lock_strength) {
  FanParams p;
  p.lock_strength = lock_strength;
  Table tb(p);
  const glm::vec2 c = tb.ring();
  const float a0 = tb.fan.angle({Part::Kind::cover});
  std::vector<float> before;
  for (int i = 0; i < 12; ++i) before.push_back(tb.rel(i));
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::cover}, around(c, 280, a0), tb.t));
  REQUIRE(tb.fan.finger_begin(2, {Part::Kind::cover}, around(c, 120, a0), tb.t));
  REQUIRE(tb.fan.locked());
  float worst = 0;
  auto deviation = [&] {
    float d = 0;
    for (int i = 0; i < 12; ++i) d = std::max(d, std::fabs(wrapped_difference(tb.rel(i), before[i])));
    return to_deg(d);
  };
  for (int k = 1; k <= 60; ++k) {
    tb.t += kStep;
    const float a = a0 - deg(40.0f * k / 60);
    tb.fan.finger_move(1, around(c, 280, a), tb.t);
    tb.fan.finger_move(2, around(c, 120, a), tb.t);
    worst = std::max(worst, deviation());
  }
  for (int k = 0; k < 240; ++k) {
    tb.t += kStep;
    tb.fan.advance_to(tb.t);
    worst = std::max(worst, deviation());
  }
  CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::cover}), a0)) == Approx(-40).margin(3));
  return {worst, deviation()};
}
}  // namespace

TEST_CASE("fan 7: two fingers lock the fan into one unit; a weak lock jiggles and settles", "[fan]") {
  const auto [strong_worst, strong_end] = turn_locked(1.0f);
  const auto [weak_worst, weak_end] = turn_locked(0.25f);
  CHECK(strong_worst < 1.0f);
  CHECK(weak_worst > 2 * strong_worst);
  CHECK(weak_end < 0.5f);
  Table tb;
  CHECK(tb.fan.set_lock(true, tb.t));
  CHECK(tb.fan.snapshot().locked);
  CHECK(tb.fan.set_lock(false, tb.t));
  CHECK_FALSE(tb.fan.locked());
}

TEST_CASE("fan 8: re-orient turns the fan as a unit until the blade lies level, label reading", "[fan]") {
  auto overshoot = [](float strength) {
    FanParams p;
    p.reorient_strength = strength;
    p.lock_strength = 1;  // a rigid lock: the overshoot is the re-orient spring's own
    Table tb(p);
    std::vector<float> before;
    for (int i = 0; i < 12; ++i) before.push_back(tb.rel(i));
    // Blade 2 points up and to the left (-134 degrees): it turns on to point
    // left (180 degrees), where its label, drawn never upside down, reads
    // left to right.
    REQUIRE(tb.fan.reorient(2, tb.t));
    auto error = [&] { return to_deg(wrapped_difference(tb.fan.angle({Part::Kind::blade, 2}), kPi)); };
    CHECK(error() == Approx(46).margin(1));
    float over = 0;
    for (int k = 0; k < 360; ++k) {
      tb.run(1.0 / 120);
      over = std::max(over, -error());  // it comes down from +46: past 0 is overshoot
    }
    CHECK(error() == Approx(0).margin(1.5));
    for (int i = 0; i < 12; ++i) CHECK(to_deg(wrapped_difference(tb.rel(i), before[i])) == Approx(0).margin(1.5));
    return over;
  };
  const float bouncy = overshoot(0.3f), stiff = overshoot(0.95f);
  INFO("overshoot weak " << bouncy << " strong " << stiff << " degrees");
  CHECK(bouncy > 2);
  CHECK(stiff < 0.5f);
}

namespace {
// Every blade wholly on the screen, in its own place, and where it lies.
void check_grid(Table& tb, float w, float h, bool level) {
  const FanParams& p = tb.fan.params();
  glm::vec2 lo{1e9f, 1e9f}, hi{-1e9f, -1e9f};
  for (int i = 0; i < 12; ++i) {
    const auto [pv, tp] = tb.fan.particles({Part::Kind::blade, i});
    for (glm::vec2 e : {tb.x(pv), tb.x(tp)}) {
      CHECK(e.x >= 0.5f * p.blade_width - 0.5f);
      CHECK(e.x <= w - 0.5f * p.blade_width + 0.5f);
      CHECK(e.y >= 0.5f * p.blade_width - 0.5f);
      CHECK(e.y <= h - 0.5f * p.blade_width + 0.5f);
      lo = glm::min(lo, e), hi = glm::max(hi, e);
    }
    CHECK(to_deg(tb.fan.angle({Part::Kind::blade, i})) == Approx(level ? 0 : -90).margin(1));
    for (int k = 0; k < i; ++k)  // no two in one cell
      CHECK(glm::length(tb.x(pv) - tb.x(tb.fan.particles({Part::Kind::blade, k})[0])) > 0.9f * p.blade_width);
  }
  CHECK(0.5f * (lo.x + hi.x) == Approx(0.5f * w).margin(2));  // centred
  CHECK(0.5f * (lo.y + hi.y) == Approx(0.5f * h).margin(2));
  CHECK(hi.y - lo.y > 0.6f * h);  // and filling it
}
}  // namespace

TEST_CASE("fan 9: grid: blades fly into cells filling the screen, re-flow on resize, and fly back", "[fan]") {
  Table tb;
  tb.fan.resize(1280, 800, tb.t);
  // A grouping to come back to.
  const glm::vec2 c = tb.ring();
  const float a5 = tb.fan.angle({Part::Kind::blade, 5});
  tb.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, 270, a5 + deg(4) * u); }, 0.25);
  tb.run(1);
  std::vector<float> grouped;
  for (int i = 0; i < 12; ++i) grouped.push_back(tb.rel(i));
  const float cover0 = tb.fan.angle({Part::Kind::cover});
  REQUIRE(tb.fan.set_grid(true, tb.t));
  tb.run(2.5);
  CHECK(tb.fan.snapshot().grid);
  CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::cover}), cover0)) == Approx(0).margin(0.5));
  check_grid(tb, 1280, 800, true);  // level: labels read left to right
  tb.fan.resize(400, 900, tb.t);  // narrow: one column
  tb.run(2.5);
  check_grid(tb, 400, 900, true);
  REQUIRE(tb.fan.set_grid(false, tb.t));
  tb.run(tb.fan.params().grid_s + 0.1);  // arrived, and the rivets' hinges have them
  for (int i = 0; i < 12; ++i) {
    CHECK(tb.fan.attached(i));
    CHECK(glm::length(tb.x(tb.fan.particles({Part::Kind::blade, i})[0]) - tb.ring()) < 1);
  }
  tb.run(2);
  for (int i = 0; i < 12; ++i) {
    INFO("blade " << i);
    CHECK(to_deg(tb.rel(i)) == Approx(to_deg(grouped[i])).margin(0.5));  // as they were
  }
}
