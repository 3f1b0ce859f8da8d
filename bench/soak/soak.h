// A day at the table, simulated at full speed: a visitor who comes now and
// then (idle gaps of minutes to hours), touches with one to ten fingers at
// a panel rate of 60 to 250 Hz, and plays with everything the fan does
// (taps, drags, flicks, the lock, tearing blades off, the grid), while the
// offscreen CPU renderer draws every 100th frame. The table sleeps between
// visits, so most of the day costs nothing; what is measured is whether a
// day of use leaves the process as it found it (memory, NaN, a fan at rest).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include <glm/vec2.hpp>

#include "daemon/table.h"
#include "renderer/renderer.h"

namespace fandeck::soak {

struct SoakOptions {
  double hours = 24;
  std::uint64_t seed = 1;
  int width = 1920, height = 1080;
  int draw_every = 100;  // input frames between two offscreen draws; 0: never
  bool verbose = false;  // a line on stderr after each visit
};

struct SoakResult {
  double simulated_h = 0;
  std::int64_t frames = 0, draws = 0, visits = 0, gestures = 0;
  double max_frame_us = 0;  // feeding one frame to the table and stepping to it
  double max_draw_us = 0;
  std::int64_t nan_repairs = 0;  // non-finite values the physics repaired, plus any seen in a snapshot
  std::int64_t unsettled = 0;    // visits after which the fan was still moving a minute later
  bool fan_at_rest_at_end = false;
};

class Soak {
 public:
  explicit Soak(const SoakOptions& options);
  SoakResult run();

 private:
  // One visit: a burst of actions at one panel rate.
  void visit();
  void act();  // one action, picked at random
  void tap(glm::vec2 p, int ms);
  void drag(Part part, float along, glm::vec2 by, int ms, bool flick);
  void lock_and_move();
  void tear_off_and_flick_back();
  void crowd();
  // Frames at the panel rate for `ms`, `at(u)` moving the fingers first.
  void during(int ms, const std::function<void(double)>& at = {});
  void frame();  // one panel frame: the fingers as a TouchFrame
  void settle(std::int64_t gap_us);  // no touch: the loop's ticks until at rest, then the gap skipped
  glm::vec2 on(Part part, float along);
  bool on_screen(glm::vec2 p) const;
  glm::vec2 clamp_to_screen(glm::vec2 p) const;
  Part random_part();
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  SoakOptions options_;
  Table table_;
  std::unique_ptr<Renderer> renderer_;
  std::mt19937_64 rng_;
  std::int64_t t_us_ = 0, frame_us_ = 8000;
  std::map<int, glm::vec2> fingers_, down_;  // finger id -> where; those already reported down
  int next_id_ = 1;
  SoakResult result_;
};

}  // namespace fandeck::soak
