// Misuse of the engine is a programming error, reported at once: an
// assertion failure in debug and sanitizer builds, std::invalid_argument in
// release builds; never a silent invalid id.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

#include "physics/magic.h"
#include "physics/world.h"
#include "rig.h"

using namespace fandeck;

namespace {

// True if `misuse` was reported the loud way for this build.
bool loud(const std::function<void()>& misuse) {
#ifdef NDEBUG
  try {
    misuse();
  } catch (const std::invalid_argument&) {
    return true;
  }
  return false;
#else
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stderr);  // the child's report is expected
    misuse();
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
#endif
}

struct Scene {
  World w;
  test::Blade blade = test::add_blade(w, {0, 0}, 0, 100, 0, 1);
};

}  // namespace

TEST_CASE("adding a record with an out-of-range particle is reported at once", "[world][misuse]") {
  CHECK(loud([] { Scene s; s.w.add(Distance{.a = -1, .b = 99999, .rest = 1}); }));
  CHECK(loud([] { Scene s; s.w.add(AngleRange{.p = 0, .q = 1, .r0 = 5, .r1 = 0}); }));
  CHECK(loud([] { Scene s; s.w.add(ScalarGoal{.s = 3}); }));
  CHECK(loud([] { Scene s; s.w.add(ShapeMatch{.body = 2}); }));
}

TEST_CASE("adding a record with a NaN rest length or goal is reported at once", "[world][misuse]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(loud([nan] { Scene s; s.w.add(Distance{.a = 0, .b = 1, .rest = nan}); }));
  CHECK(loud([nan] { Scene s; s.w.add(PointGoal{.p = 1, .goal = {nan, 0}}); }));
  CHECK(loud([] { Scene s; s.w.add(Distance{.a = 0, .b = 1, .rest = -5}); }));
}

TEST_CASE("an id of the wrong kind, an unknown id or condition is reported at once", "[world][misuse]") {
  CHECK(loud([] { Scene s; s.w.get<Grab>(s.blade.rod); }));
  CHECK(loud([] { Scene s; s.w.enable(ConstraintId{kind_of<Grab>(), 12345}, true); }));
  CHECK(loud([] { Scene s; s.w.fly(s.blade.rod, {0, 0}, 1); }));
  CHECK(loud([] { Scene s; s.w.add(PointGoal{.p = 1}, Stiffness::rigid(), 7); }));
  CHECK(loud([] { Scene s; (void)s.w.x(2); }));
}

TEST_CASE("a valid record is accepted and is not reported", "[world][misuse]") {
  CHECK_FALSE(loud([] { Scene s; s.w.add(Distance{.a = 0, .b = 1, .rest = 10}); s.w.step(); }));
  Scene s;
  const ConstraintId id = s.w.add(PointGoal{.p = 1, .goal = {5, 5}});
  CHECK(s.w.valid(id));
  CHECK(s.w.get<PointGoal>(id).goal == glm::vec2{5, 5});
}

TEST_CASE("a rider that is out of range, pinned, its own frame or riding twice is reported at once", "[world][misuse]") {
  auto cond = [](World& w) { return w.add_condition([](const World&) { return true; }); };
  CHECK(loud([&] { Scene s; s.w.add_rider(7, 0, 1, {0.5f, 0}, cond(s.w)); }));
  CHECK(loud([&] { Scene s; s.w.add_rider(0, 0, 1, {0.5f, 0}, cond(s.w)); }));
  CHECK(loud([&] { Scene s; const int p = s.w.add_particle({5, 5}, 0); s.w.add_rider(p, 0, 1, {0.5f, 0}, cond(s.w)); }));
  CHECK(loud([&] {
    Scene s;
    const int p = s.w.add_particle({5, 5}, 1), c = cond(s.w);
    s.w.add_rider(p, 0, 1, {0.5f, 0}, c);
    s.w.add_rider(p, 0, 1, {0.2f, 0}, c);
  }));
  CHECK(loud([] { Scene s; s.w.add_rider(s.w.add_particle({5, 5}, 1), 0, 1, {0.5f, 0}, 3); }));  // no such condition
  CHECK_FALSE(loud([&] { Scene s; s.w.add_rider(s.w.add_particle({5, 5}, 1), 0, 1, {0.5f, 0}, cond(s.w)); s.w.step(); }));
}

TEST_CASE("lightening no record, under no condition or a kind solved once a substep is reported at once",
          "[world][misuse]") {
  auto cond = [](World& w) { return w.add_condition([](const World&) { return true; }); };
  CHECK(loud([&] { Scene s; s.w.lighten(ConstraintId{kind_of<Distance>(), 99}, cond(s.w)); }));
  CHECK(loud([] { Scene s; s.w.lighten(s.blade.rod, 4); }));  // no such condition
  CHECK(loud([&] { Scene s; s.w.lighten(s.w.add(Telekinesis{.p = 1}), cond(s.w)); }));
  CHECK_FALSE(loud([&] { Scene s; s.w.lighten(s.blade.rod, cond(s.w)); s.w.step(); }));
}
