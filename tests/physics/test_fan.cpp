// Scenario tests of the fan deck, driven through the intent API with
// simulated fingers (timestamps in microseconds, one event per step).
#include <catch2/catch.hpp>

#include <random>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

using namespace fandeck;

namespace {

float deg(float d) { return d * kPi / 180; }
float to_deg(float r) { return r * 180 / kPi; }
constexpr std::int64_t kStep = 1000000 / 120 + 1;  // a little over one step

struct Table {
  Fan fan;
  std::int64_t t = 0;
  explicit Table(FanParams p = {}) : fan(demo_catalogue(), p) {}
  void run(double seconds) {
    t += static_cast<std::int64_t>(seconds * 1e6);
    fan.advance_to(t);
  }
  glm::vec2 x(int particle) const { return fan.world().x(particle); }
  glm::vec2 ring() const { return x(fan.particles({Part::Kind::cover})[0]); }
  // A point at share `along` of a part, where a finger would touch it.
  glm::vec2 on(Part part, float along) const {
    const auto [p, q] = fan.particles(part);
    return x(p) + along * (x(q) - x(p));
  }
  float rel(int i) const {  // blade i from its predecessor (the cover for 0)
    const Part prev = i == 0 ? Part{Part::Kind::cover} : Part{Part::Kind::blade, i - 1};
    return wrapped_difference(fan.angle({Part::Kind::blade, i}), fan.angle(prev));
  }
  // Drag finger `id` from `from` along `path(u)` for `seconds`, then lift it.
  template <class Path>
  float drag(int id, Part part, Path path, double seconds, glm::vec2 release_v = {0, 0}, bool lift = true) {
    REQUIRE(fan.finger_begin(id, part, path(0.0f), t));
    float worst = 0;
    const int n = static_cast<int>(seconds * 120);
    glm::vec2 last = path(0.0f);
    for (int k = 1; k <= n; ++k) {
      t += kStep;
      const glm::vec2 f = path(static_cast<float>(k) / n);
      fan.finger_move(id, f, t);  // steps up to t (toward `last`), then aims at f
      if (k > 6) worst = std::max(worst, glm::length(grip_point(id, part, last) - last));
      last = f;
    }
    if (lift) fan.finger_end(id, path(1.0f), release_v, t);
    return worst;
  }
  // Where the touched point of the part is now (its share along, as touched).
  glm::vec2 grip_point(int, Part part, glm::vec2 f) const {
    const auto [p, q] = fan.particles(part);
    const glm::vec2 a = x(p), d = x(q) - a;
    const float u = std::clamp(glm::dot(f - a, d) / glm::dot(d, d), 0.0f, 1.0f);
    return a + u * d;
  }
};

glm::vec2 around(glm::vec2 c, float r, float a) { return c + r * unit_at(a); }

}  // namespace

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
  // Move the whole fan by its cover, gripped near the rivet, fast: blades lag
  // (jiggle) and settle back.
  const glm::vec2 start = tb.on({Part::Kind::cover}, 0.15f);
  const glm::vec2 out = glm::normalize(start - c);
  float jiggle = 0;
  REQUIRE(tb.fan.finger_begin(2, {Part::Kind::cover}, start, tb.t));
  for (int k = 1; k <= 30; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(2, start + 8.0f * k * out, tb.t);
    for (int i = 1; i < 12; ++i) jiggle = std::max(jiggle, std::fabs(to_deg(tb.rel(i)) - 12));
  }
  for (int k = 0; k < 60; ++k) {  // hold still while the fan catches up
    tb.t += kStep;
    tb.fan.finger_move(2, start + 240.0f * out, tb.t);
    for (int i = 1; i < 12; ++i) jiggle = std::max(jiggle, std::fabs(to_deg(tb.rel(i)) - 12));
  }
  tb.fan.finger_end(2, start + 240.0f * out, {0, 0}, tb.t);
  CHECK(jiggle > 0.5f);
  tb.run(3);
  for (int i = 1; i < 12; ++i) CHECK(to_deg(tb.rel(i)) == Approx(12).margin(0.3));
  CHECK(glm::length(tb.ring() - c) > 150);
  // Sub-blades hinge on their blade and bloom about it alike.
  tb.fan.tap({Part::Kind::blade, 2}, tb.t);
  tb.run(1.5);
  const Part blade2{Part::Kind::blade, 2};
  const float sub0 = wrapped_difference(tb.fan.angle({Part::Kind::sub_blade, 2, 0}), tb.fan.angle(blade2));
  CHECK(to_deg(sub0) == Approx(8).margin(0.5));
  const auto hinge = tb.fan.particles({Part::Kind::sub_blade, 2, 3})[0];
  CHECK(glm::length(tb.x(hinge) - tb.on(blade2, 0.55f)) < 0.5f);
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
      REQUIRE(tb.rel(i) >= deg(-0.5f));
      span += tb.rel(i);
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
  // It moves freely: carry it far away.
  const glm::vec2 held = g + 400.0f * out;
  for (int k = 1; k <= 40; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(1, held + glm::vec2{5.0f * k, 0}, tb.t);
  }
  CHECK(glm::length(tb.x(tb.fan.particles(six)[0]) - c) > 300);
  // Brought back near the ring and let go: it docks into its slot.
  glm::vec2 finger = held + glm::vec2{200, 0};
  for (int k = 1; k <= 90; ++k) {
    tb.t += kStep;
    finger += 0.06f * (c - tb.x(tb.fan.particles(six)[0]));
    tb.fan.finger_move(1, finger, tb.t);
  }
  INFO("hinge off the ring by " << glm::length(tb.x(tb.fan.particles(six)[0]) - c));
  tb.fan.finger_end(1, finger, {0, 0}, tb.t);
  tb.run(0.6);
  CHECK(tb.fan.attached(6));
  CHECK(tb.rel(6) > deg(2));
  CHECK(tb.rel(7) > deg(2));
  // Lucky shot: detach, carry off, flick toward the fan inside the cone, at any aim in it.
  for (float aim : {-15.0f, 0.0f, 15.0f, 40.0f, -40.0f}) {
    const glm::vec2 start = tb.on(six, 0.9f), dir = glm::normalize(start - tb.ring());
    tb.drag(1, six, [&](float u) { return start + 500 * u * dir; }, 0.5, {0, 0}, false);
    REQUIRE_FALSE(tb.fan.attached(6));
    const glm::vec2 hinge = tb.x(tb.fan.particles(six)[0]);
    const float toward = direction_angle(tb.ring() - hinge) + deg(aim);
    tb.t += kStep;
    tb.fan.finger_end(1, tb.on(six, 0.9f), 1500.0f * unit_at(toward), tb.t);
    tb.run(1.2);
    INFO("aim " << aim);
    if (std::fabs(aim) <= 20) {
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

TEST_CASE("fan 8: re-orient turns the fan as a unit until the blade is upright", "[fan]") {
  auto overshoot = [](float strength) {
    FanParams p;
    p.reorient_strength = strength;
    p.lock_strength = 1;  // a rigid lock: the overshoot is the re-orient spring's own
    Table tb(p);
    std::vector<float> before;
    for (int i = 0; i < 12; ++i) before.push_back(tb.rel(i));
    REQUIRE(tb.fan.reorient(2, tb.t));
    float over = 0;
    for (int k = 0; k < 360; ++k) {
      tb.run(1.0 / 120);
      const float a = to_deg(wrapped_difference(tb.fan.angle({Part::Kind::blade, 2}), deg(-90)));
      over = std::max(over, a);  // blade 2 starts counter-clockwise of upright: overshoot is > 0
    }
    CHECK(to_deg(wrapped_difference(tb.fan.angle({Part::Kind::blade, 2}), deg(-90))) == Approx(0).margin(1.5));
    for (int i = 0; i < 12; ++i) CHECK(to_deg(wrapped_difference(tb.rel(i), before[i])) == Approx(0).margin(1.5));
    return over;
  };
  const float bouncy = overshoot(0.3f), stiff = overshoot(0.95f);
  CHECK(bouncy > stiff + 1);
}

TEST_CASE("fan 9: grid: blades fly into cells in time, re-flow on resize, and fly back", "[fan]") {
  Table tb;
  tb.fan.resize(1280, 800, tb.t);
  REQUIRE(tb.fan.set_grid(true, tb.t));
  const FanParams& p = tb.fan.params();
  const float cw = p.blade_width + p.grid_gap;
  for (double wait : {0.6 + 1.0 / 120, 1.0}) {  // arrived by the deadline; then held
    tb.run(wait);
    for (int i = 0; i < 12; ++i) {
      const auto [pv, tp] = tb.fan.particles({Part::Kind::blade, i});
      CHECK(tb.x(pv).x == Approx(p.grid_gap + 0.5f * p.blade_width + i * cw).margin(1.5));
      CHECK(tb.x(pv).y == Approx(p.grid_gap + p.blade_length).margin(1.5));
      CHECK(tb.x(tp).y < tb.x(pv).y - 290);  // upright
    }
  }
  CHECK(tb.fan.snapshot().grid);
  tb.fan.resize(400, 900, tb.t);  // 5 columns
  tb.run(1.5);
  const auto pv7 = tb.fan.particles({Part::Kind::blade, 7})[0];
  CHECK(tb.x(pv7).x == Approx(p.grid_gap + 0.5f * p.blade_width + 2 * cw).margin(1));
  CHECK(tb.x(pv7).y == Approx(2 * p.grid_gap + 2 * p.blade_length).margin(1));
  REQUIRE(tb.fan.set_grid(false, tb.t));
  tb.run(0.6 + 2.0 / 120);
  for (int i = 0; i < 12; ++i) {
    CHECK(tb.fan.attached(i));
    CHECK(glm::length(tb.x(tb.fan.particles({Part::Kind::blade, i})[0]) - tb.ring()) < 1);
  }
  tb.run(2);
  for (int i = 1; i < 12; ++i) CHECK(to_deg(tb.rel(i)) == Approx(12).margin(0.5));
}

TEST_CASE("fan 10: scene 0 has natural constraints only", "[fan]") {
  FanParams natural;
  natural.magic = false;
  Table tb(natural), magic;
  CHECK_FALSE(tb.fan.set_lock(true, tb.t));
  CHECK_FALSE(tb.fan.reorient(3, tb.t));
  CHECK_FALSE(tb.fan.set_grid(true, tb.t));
  // No detach, however hard the pull.
  REQUIRE(tb.fan.finger_begin(9, {Part::Kind::cover}, tb.on({Part::Kind::cover}, 0.5f), tb.t));
  const glm::vec2 g = tb.on({Part::Kind::blade, 6}, 0.9f), out = glm::normalize(g - tb.ring());
  tb.drag(1, {Part::Kind::blade, 6}, [&](float u) { return g + 400 * u * out; }, 0.4);
  tb.run(1);
  CHECK(tb.fan.attached(6));
  // A natural grip lags the finger; the super-strength grip does not.
  auto leaf = [](Table& t) {
    const glm::vec2 c = t.ring();
    const float a0 = t.fan.angle({Part::Kind::blade, 5});
    const float r = 270, speed = 500;
    return t.drag(1, {Part::Kind::blade, 5}, [&](float u) { return around(c, r, a0 + u * speed * 0.2f / r); }, 0.2);
  };
  Table n2(natural);
  const float lag_natural = leaf(n2), lag_magic = leaf(magic);
  CHECK(lag_magic <= 1.0f);
  CHECK(lag_natural > 2.0f);
}

TEST_CASE("fan: replaying the same events in any chunks gives bit-identical state", "[fan][determinism]") {
  auto replay = [](std::int64_t chunk) {
    Fan f;
    std::int64_t t = 0;
    auto go = [&](std::int64_t until) {
      while (t < until) f.advance_to(t = std::min(until, t + chunk));
    };
    const glm::vec2 c = f.world().x(f.particles({Part::Kind::cover})[0]);
    go(100000);
    f.finger_begin(1, {Part::Kind::blade, 3}, c + 270.0f * unit_at(f.angle({Part::Kind::blade, 3})), t);
    for (int k = 0; k < 50; ++k) {
      go(t + 7000);
      f.finger_move(1, c + 270.0f * unit_at(deg(-120) + deg(0.5f) * k), t);
    }
    f.finger_end(1, c + 270.0f * unit_at(deg(-95)), {300, -200}, t);
    go(t + 50000);
    f.tap({Part::Kind::cover}, t);
    go(t + 300000);
    f.set_grid(true, t);
    go(t + 400000);
    f.resize(600, 800, t);
    go(t + 800000);
    std::uint64_t h = f.world().hash();
    return h;
  };
  const std::uint64_t a = replay(1000000);
  CHECK(replay(1) == a);
  CHECK(replay(3333) == a);
  CHECK(replay(16667) == a);
}

TEST_CASE("fan: bad input never crashes or poisons the fan", "[fan][safety]") {
  Table tb;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::blade, 99}, {10, 10}, tb.t));
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::sub_blade, 2, 42}, {10, 10}, tb.t));
  CHECK_FALSE(tb.fan.finger_begin(1, {Part::Kind::cover}, {nan, 0}, tb.t));
  tb.fan.finger_move(77, {1, 1}, tb.t);
  tb.fan.finger_end(77, {1, 1}, {nan, nan}, tb.t);
  tb.fan.tap({Part::Kind::blade, -5}, tb.t);
  CHECK_FALSE(tb.fan.reorient(400, tb.t));
  tb.fan.resize(-1, nan, tb.t);
  REQUIRE(tb.fan.finger_begin(1, {Part::Kind::blade, 1}, tb.on({Part::Kind::blade, 1}, 0.9f), tb.t));
  tb.fan.finger_move(1, {1e30f, -1e30f}, tb.t + 10000);
  tb.fan.finger_end(1, {0, 0}, {1e30f, nan}, tb.t + 20000);
  tb.fan.advance_to(tb.t - 500000);            // backwards: ignored
  tb.fan.advance_to(std::int64_t(1) << 62);    // absurd: skipped, not spun
  CHECK(tb.fan.world().all_finite());
  CHECK(tb.fan.hit_test({nan, nan}).kind == Part::Kind::none);
}
