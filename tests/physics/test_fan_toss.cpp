// Scene 4 through the intent API: a blade torn off with the cover held jerks
// the fan a little, and is tossed back toward the fan at an angle off the
// line from its hinge to the ring (the lucky shot).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "physics/angle.h"
#include "physics/fan.h"
#include "tests/physics/fan_table.h"

using namespace fandeck;
using namespace fandeck::fan_test;

namespace {

const Part kCover{Part::Kind::cover};
constexpr glm::vec2 kScreen{1280, 800};  // the fan's default screen

// A finger holds the cover while another pulls blade `b`, gripped near its
// tip, straight out from the ring for 200 px; the cover's finger lifts, the
// blade's (finger 1) stays down.
void tear_off(Table& tb, int b) {
  const Part blade{Part::Kind::blade, b};
  const glm::vec2 hold = tb.on(kCover, 0.5f);
  REQUIRE(tb.fan.finger_begin(9, kCover, hold, tb.t));
  const glm::vec2 g = tb.on(blade, 0.9f), out = glm::normalize(g - tb.ring());
  tb.drag(1, blade, [&](float u) { return g + 200 * u * out; }, 0.2, {0, 0}, false);
  tb.fan.finger_end(9, hold, {0, 0}, tb.t);
  REQUIRE_FALSE(tb.fan.attached(b));
}

// Finger 1 holds blade `b` still for a moment, then throws it: four events
// at `speed`, each aimed `off_deg` off the line from the blade's hinge to
// the ring as it is then, and lets go moving so. Returns the last direction.
glm::vec2 toss(Table& tb, int b, float off_deg, float speed) {
  const Part blade{Part::Kind::blade, b};
  glm::vec2 at = tb.on(blade, 0.9f), dir{0, 0};
  for (int k = 0; k < 30; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(1, at, tb.t);
  }
  auto aim = [&] {
    const glm::vec2 hinge = tb.x(tb.fan.particles(blade)[0]);
    return unit_at(direction_angle(tb.ring() - hinge) + deg(off_deg));
  };
  for (int k = 0; k < 4; ++k) {
    dir = aim();
    at += (speed / 120) * dir;
    tb.t += kStep;
    tb.fan.finger_move(1, at, tb.t);
  }
  tb.t += kStep;
  tb.fan.advance_to(tb.t);
  dir = aim();  // off the line as it is at the release
  tb.fan.finger_end(1, at, speed * dir, tb.t);
  return dir;
}

bool on_screen(glm::vec2 p) { return p.x >= 0 && p.y >= 0 && p.x <= kScreen.x && p.y <= kScreen.y; }

}  // namespace

TEST_CASE("a blade tossed 35 degrees off the line to the ring flies off with its throw, bends in and docks at its slot",
          "[fan][lucky]") {
  for (float side : {-1.0f, 1.0f}) {
    INFO("side " << side);
    Table tb;
    tb.run(0.5);
    const Part six{Part::Kind::blade, 6};
    tear_off(tb, 6);
    const glm::vec2 dir = toss(tb, 6, side * 35, 1400);
    const int hinge = tb.fan.particles(six)[0];
    const glm::vec2 start = tb.on(six, 0.9f);  // where the finger let go
    tb.t += kStep;
    tb.fan.advance_to(tb.t);
    // The flight begins with the release velocity: off the line, not from rest.
    const glm::vec2 first = tb.on(six, 0.9f) - start;
    CHECK(glm::length(first) > 0.8f * 1400 / 120);
    CHECK(glm::dot(glm::normalize(first), dir) > std::cos(deg(10)));
    // ... then bends into the slot and lands on the ring.
    tb.run(1.2);
    CHECK(tb.fan.attached(6));
    CHECK(glm::length(tb.x(hinge) - tb.ring()) < 1);
    CHECK(tb.rel(6) > deg(2));  // between blades 5 and 7
    CHECK(tb.rel(7) > deg(2));
  }
}

TEST_CASE("a blade tossed 60 degrees off the line to the ring misses, stays on the screen and can be picked up again",
          "[fan][lucky]") {
  Table tb;
  tb.run(0.5);
  const Part six{Part::Kind::blade, 6};
  tear_off(tb, 6);
  toss(tb, 6, 60, 2000);
  tb.run(3);
  REQUIRE_FALSE(tb.fan.attached(6));
  for (int p : tb.fan.particles(six)) CHECK(on_screen(tb.x(p)));  // the edge kept it in
  // Picked up where it lies and tossed straight at the ring: it docks.
  const glm::vec2 mid = tb.on(six, 0.6f);
  REQUIRE(tb.fan.hit_test(mid) == six);
  REQUIRE(tb.fan.finger_begin(1, six, mid, tb.t));
  toss(tb, 6, 0, 1400);
  tb.run(1.2);
  CHECK(tb.fan.attached(6));
  CHECK(glm::length(tb.x(tb.fan.particles(six)[0]) - tb.ring()) < 1);
}

TEST_CASE("tearing a blade off with the cover held jerks the rivet a few pixels and it springs back to where it stood",
          "[fan][detach]") {
  Table tb;
  tb.run(0.5);
  const glm::vec2 ring0 = tb.ring();
  float peak = 0;
  const Part six{Part::Kind::blade, 6};
  const glm::vec2 hold = tb.on(kCover, 0.5f);
  REQUIRE(tb.fan.finger_begin(9, kCover, hold, tb.t));
  const glm::vec2 g = tb.on(six, 0.9f), out = glm::normalize(g - tb.ring());
  REQUIRE(tb.fan.finger_begin(1, six, g, tb.t));
  for (int k = 1; k <= 30; ++k) {  // 960 px/s straight out
    tb.t += kStep;
    tb.fan.finger_move(1, g + 8.0f * static_cast<float>(k) * out, tb.t);
    tb.fan.finger_move(9, hold, tb.t);
    peak = std::max(peak, glm::length(tb.ring() - ring0));
  }
  REQUIRE_FALSE(tb.fan.attached(6));
  for (int k = 0; k < 30; ++k) {  // the cover still held
    tb.t += kStep;
    tb.fan.finger_move(9, hold, tb.t);
    peak = std::max(peak, glm::length(tb.ring() - ring0));
  }
  tb.fan.finger_end(9, hold, {0, 0}, tb.t);
  tb.fan.finger_end(1, tb.on(six, 0.9f), {0, 0}, tb.t);
  for (int k = 0; k < 240; ++k) {
    tb.t += kStep;
    tb.fan.advance_to(tb.t);
    peak = std::max(peak, glm::length(tb.ring() - ring0));
  }
  CHECK(peak > 0.5f);  // a jerk you see...
  CHECK(peak <= 30);   // ...a small one
  CHECK(glm::length(tb.ring() - ring0) < 1);  // and back
}

TEST_CASE("a blade left lying away from the fan slots in when the fan is brought to it by its cover",
          "[fan][detach]") {
  Table tb;
  tb.run(0.5);
  const Part six{Part::Kind::blade, 6};
  tear_off(tb, 6);
  const int hinge = tb.fan.particles(six)[0];
  // Carried 300 px further out and let go at rest: it stays where it lies.
  const glm::vec2 from = tb.on(six, 0.9f), out = glm::normalize(tb.x(hinge) - tb.ring());
  for (int k = 1; k <= 60; ++k) {
    tb.t += kStep;
    tb.fan.finger_move(1, from + 300.0f * (k / 60.0f) * out, tb.t);
  }
  tb.fan.finger_end(1, from + 300.0f * out, {0, 0}, tb.t);
  tb.run(1);
  REQUIRE_FALSE(tb.fan.attached(6));
  const glm::vec2 lies = tb.x(hinge);
  REQUIRE(glm::length(lies - tb.ring()) > 300);
  // The fan dragged by its cover until its ring is beside the loose blade's
  // rivet (no finger on the blade): it slots in, at its place between 5 and 7.
  const glm::vec2 grip = tb.on(kCover, 0.3f), shift = lies - tb.ring() - 30.0f * out;
  tb.drag(2, kCover, [&](float u) { return grip + u * shift; }, 1.0);
  tb.run(1.5);
  CHECK(tb.fan.attached(6));
  CHECK(glm::length(tb.x(hinge) - tb.ring()) < 1);
  CHECK(tb.rel(6) > deg(2));
  CHECK(tb.rel(7) > deg(2));
}
