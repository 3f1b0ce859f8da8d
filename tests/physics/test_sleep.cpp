// Sleep that engages: the default fan falls fully asleep after every kind of
// interaction, an asleep fan costs no work, and waking is exact.
#include <catch2/catch.hpp>

#include <functional>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"

using namespace fandeck;

namespace {

constexpr std::int64_t kStep = 1000000 / 120 + 1;

struct Table {
  Fan fan;
  std::int64_t t = 0;
  glm::vec2 x(int p) const { return fan.world().x(p); }
  glm::vec2 ring() const { return x(fan.particles({Part::Kind::cover})[0]); }
  glm::vec2 on(Part part, float u) const {
    const auto [p, q] = fan.particles(part);
    return x(p) + u * (x(q) - x(p));
  }
  // Seconds until every particle and scalar sleeps (at most `limit`).
  double until_asleep(double limit = 6) {
    const std::int64_t t0 = t;
    while (!fan.world().asleep() && t - t0 < limit * 1e6) fan.advance_to(t += kStep);
    return (t - t0) / 1e6;
  }
  void leaf(int blade, float degrees, int id = 1) {
    const float a0 = fan.angle({Part::Kind::blade, blade});
    REQUIRE(fan.finger_begin(id, {Part::Kind::blade, blade}, ring() + 270.0f * unit_at(a0), t));
    for (int k = 1; k <= 40; ++k)
      fan.finger_move(id, ring() + 270.0f * unit_at(a0 + degrees * kPi / 180 * k / 40), t += kStep);
    fan.finger_end(id, ring() + 270.0f * unit_at(a0 + degrees * kPi / 180), {0, 0}, t);
  }
  void detach(int blade) {
    fan.finger_begin(9, {Part::Kind::cover}, on({Part::Kind::cover}, 0.5f), t);
    const glm::vec2 g = on({Part::Kind::blade, blade}, 0.9f), out = glm::normalize(g - ring());
    fan.finger_begin(1, {Part::Kind::blade, blade}, g, t);
    for (int k = 1; k <= 60; ++k) fan.finger_move(1, g + 8.0f * k * out, t += kStep);
    fan.finger_end(9, on({Part::Kind::cover}, 0.5f), {0, 0}, t);
    fan.finger_end(1, g + 480.0f * out, {0, 0}, t += kStep);
  }
};

}  // namespace

TEST_CASE("the fan falls fully asleep after a leaf, close, open, detach, grid and back", "[sleep][fan]") {
  Table tb;
  CHECK(tb.until_asleep() < 3);  // a fresh fan settles into its layout
  tb.leaf(5, 25);
  CHECK(tb.until_asleep() < 4);  // the grouping springs settle the pushed neighbours
  tb.fan.tap({Part::Kind::cover}, tb.t);  // close
  CHECK(tb.until_asleep() < 3);
  tb.fan.tap({Part::Kind::cover}, tb.t);  // open
  CHECK(tb.until_asleep() < 3);
  tb.detach(6);
  REQUIRE_FALSE(tb.fan.attached(6));
  CHECK(tb.until_asleep() < 3);
  tb.fan.set_grid(true, tb.t);
  CHECK(tb.until_asleep() < 3);
  tb.fan.set_grid(false, tb.t);
  CHECK(tb.until_asleep() < 5);  // flown home with momentum, then seated by the hinges
  CHECK(tb.fan.at_rest());
  // Asleep means still: no creep, bit for bit, however long it is left.
  const std::uint64_t still = tb.fan.world().hash();
  tb.fan.advance_to(tb.t += 30'000'000);
  CHECK(tb.fan.world().hash() == still);
  CHECK(tb.fan.world().asleep());
}

TEST_CASE("a finger on an asleep fan wakes what it moves, and the push reaches the neighbours", "[sleep][fan]") {
  Table tb;
  REQUIRE(tb.until_asleep() < 3);
  const float next = tb.fan.angle({Part::Kind::blade, 6});
  tb.leaf(5, 30);  // far past blade 6's slot: the ordering must push it on
  CHECK_FALSE(tb.fan.world().asleep());
  CHECK(wrapped_difference(tb.fan.angle({Part::Kind::blade, 6}), next) > 10 * kPi / 180);
  CHECK(wrapped_difference(tb.fan.angle({Part::Kind::blade, 6}), tb.fan.angle({Part::Kind::blade, 5})) > 0);
}

namespace {
// Leaf, fall asleep, stay idle for `idle_us` of fan time (0: the idle steps
// are skipped, as the Table does), then the same interaction and settle.
std::uint64_t after_idle(std::int64_t idle_us, std::uint64_t* asleep_hash) {
  Table tb;
  tb.leaf(3, -8);
  REQUIRE(tb.until_asleep() < 3);
  *asleep_hash = tb.fan.world().hash();
  tb.fan.advance_to(tb.t += idle_us);
  CHECK(tb.fan.world().hash() == *asleep_hash);
  tb.leaf(7, 15);
  tb.fan.tap({Part::Kind::cover}, tb.t);
  tb.fan.advance_to(tb.t += 1'500'000);
  return tb.fan.world().hash();
}
}  // namespace

TEST_CASE("waking is exact: an asleep fan stepped is bit-identical to one whose idle steps were skipped",
          "[sleep][fan][determinism]") {
  std::uint64_t a0 = 0, b0 = 0, c0 = 0;
  const std::uint64_t stepped = after_idle(5'000'000, &a0);  // 600 idle steps
  const std::uint64_t skipped = after_idle(0, &b0);
  const std::uint64_t long_idle = after_idle(3'600'000'000, &c0);  // an hour (catch-up capped)
  CHECK(a0 == b0);
  CHECK(stepped == skipped);
  CHECK(long_idle == skipped);
}

namespace {
// Each intent given to an asleep fan, left idle for `idle_us` of fan time
// first (its conditions read once, then not again until something changes)
// or not at all (they are read at its next step anyway): positions after
// the next step and after the fan has rested again.
std::vector<std::uint64_t> intents_after_idle(std::int64_t idle_us) {
  using Intent = std::function<void(Fan&, std::int64_t)>;
  const Part cover{Part::Kind::cover}, blade{Part::Kind::blade, 5};
  const Intent intents[] = {
      [](Fan& f, std::int64_t t) { f.set_lock(true, t); },
      [](Fan& f, std::int64_t t) { f.set_lock(false, t); },
      [&](Fan& f, std::int64_t t) { f.tap(blade, t); },  // bloom
      [&](Fan& f, std::int64_t t) { f.tap(blade, t); },  // fold
      [](Fan& f, std::int64_t t) { f.reorient(4, t); },
      [&](Fan& f, std::int64_t t) { f.tap(cover, t); },  // close (ends the re-orient)
      [&](Fan& f, std::int64_t t) { f.tap(cover, t); },  // open
      [](Fan& f, std::int64_t t) { f.set_grid(true, t); },
      [](Fan& f, std::int64_t t) { f.resize(1000, 700, t); },
      [](Fan& f, std::int64_t t) { f.set_grid(false, t); },
      [](Fan& f, std::int64_t t) { f.set_magic(false, t); },
      [](Fan& f, std::int64_t t) { f.set_magic(true, t); },
  };
  Table tb;
  tb.leaf(3, -8);
  std::vector<std::uint64_t> seen;
  for (const Intent& intent : intents) {
    REQUIRE(tb.until_asleep(8) < 8);
    tb.fan.advance_to(tb.t += idle_us);
    intent(tb.fan, tb.t);
    tb.fan.advance_to(tb.t += kStep);
    seen.push_back(tb.fan.world().hash());
  }
  REQUIRE(tb.until_asleep(8) < 8);
  seen.push_back(tb.fan.world().hash());
  return seen;
}
}  // namespace

TEST_CASE("an asleep fan left idle picks up every intent at its next step, as one that was not left idle",
          "[sleep][fan][determinism]") {
  const std::vector<std::uint64_t> idle = intents_after_idle(2'000'000), busy = intents_after_idle(0);
  REQUIRE(idle.size() == busy.size());
  for (std::size_t k = 0; k < idle.size(); ++k) {
    INFO("after intent " << k);
    CHECK(idle[k] == busy[k]);
  }
}

namespace {
// The fastest particle, px/s: what a creep that never sleeps would show.
float fastest(const Fan& fan) {
  float v = 0;
  for (int i = 0; i < fan.world().particle_count(); ++i) v = std::max(v, glm::length(fan.world().velocity(i)));
  return v;
}
}  // namespace

// A touch lost mid-drag (a touchscreen unplugged) ends with no velocity
// wherever the finger was: the fan must rest after it like after any release.
TEST_CASE("the fan falls asleep after a cover drag let go mid-way, either way, and after leafs and a lock", "[sleep][fan]") {
  const glm::vec2 pushes[] = {{0, -150}, {0, 150}, {-120, 0}, {90, 90}};
  for (glm::vec2 push : pushes) {
    Table tb;
    REQUIRE(tb.until_asleep() < 3);
    tb.leaf(4, -5);
    tb.leaf(8, 6);
    REQUIRE(tb.until_asleep() < 4);
    const glm::vec2 g = tb.on({Part::Kind::cover}, 0.5f);
    REQUIRE(tb.fan.finger_begin(3, {Part::Kind::cover}, g, tb.t));
    for (int k = 1; k <= 36; ++k) tb.fan.finger_move(3, g + push * (k / 36.0f), tb.t += kStep);
    tb.fan.finger_end(3, g + push, {0, 0}, tb.t);
    INFO("push (" << push.x << ", " << push.y << "): fastest " << fastest(tb.fan) << " px/s");
    CHECK(tb.until_asleep(10) < 4);
    INFO("then fastest " << fastest(tb.fan) << " px/s");
    CHECK(tb.fan.at_rest());
  }
}

// WorldConfig::scalar_rest is the one threshold under which a scalar counts
// as at rest: an open state creeping at ~1e-3 per substep is moving by the
// default (1e-6) and resting, so asleep, by a coarser one.
TEST_CASE("a slowly creeping scalar sleeps only once its creep is under WorldConfig::scalar_rest",
          "[sleep][world]") {
  auto creeping = [](float scalar_rest) {
    WorldConfig c;
    c.scalar_rest = scalar_rest;
    auto w = std::make_unique<World>(c);
    const int s = w->add_scalar(0, 1);
    w->add(ScalarGoal{.s = s, .goal = 1}, Stiffness::spring(0.05f));  // ~1e-3 per substep at most
    return w;
  };
  auto fine = creeping(1e-6f), coarse = creeping(1e-2f);
  fine->advance_us(1'000'000);
  coarse->advance_us(1'000'000);
  CHECK_FALSE(fine->asleep());
  CHECK_FALSE(fine->at_rest());
  CHECK(fine->scalar(0) > 0.01f);  // it does move
  CHECK(coarse->asleep());
  CHECK(coarse->at_rest());
}
