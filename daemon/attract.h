// Attract: what a kiosk table does while nobody uses it.
//
//   live --(attract_after_s without a touch)--> attract: the fan plays a
//            recording (the bundled tour) over and over
//   live/attract --(blank_after_s without a touch)--> blank: the screen is
//            black and nothing is drawn or presented
//   attract/blank --(a touch)--> live: the fan is back in its home layout
//
// The touch that stops the loop or wakes the screen is not acted on: its
// contacts are swallowed until they lift. Time comes in (the events'
// CLOCK_MONOTONIC microseconds), so tests drive the clock.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gestures/touch_frame.h"

namespace fandeck {

class Table;

enum class Mode { live, attract, blank };
const char* to_string(Mode m);

struct AttractSettings {
  double attract_after_s = 0;  // 0: never
  double blank_after_s = 0;    // 0: never
};

// A bundled recording (next to the sources in a build tree, under
// <datadir>/fandeck once installed); empty if neither exists.
std::string bundled_recording(const std::string& name);
// The tour (scenes 1 to 5, magic on): `fandeck demo` and the attract loop.
inline std::string bundled_tour() { return bundled_recording("tour.yml"); }

class Attract {
 public:
  // `loop`: the recording's frames, in its own time (empty: the attract
  // loop is off even with attract_after_s set).
  Attract(const AttractSettings& settings, std::vector<TouchFrame> loop, std::int64_t now_us);

  Mode mode() const { return mode_; }
  // A touch frame from a person at frame.t_us. Returns what the table
  // should act on: the frame without the contacts that only stopped the
  // loop or woke the screen (and every contact they go on with).
  TouchFrame touch(const TouchFrame& frame, Table& table);
  // Time passes: changes mode when due, feeds the loop's frames up to now.
  void advance(std::int64_t now_us, Table& table);
  // The next time advance() has something to do.
  std::optional<std::int64_t> next_deadline() const;

 private:
  void enter(Mode m, std::int64_t now_us, Table& table);
  std::int64_t loop_span_us() const;

  AttractSettings settings_;
  std::vector<TouchFrame> loop_;
  Mode mode_ = Mode::live;
  std::int64_t last_touch_us_;
  std::int64_t loop_start_us_ = 0;  // when the current pass of the loop began
  std::size_t next_ = 0;            // the loop's next frame
  std::set<std::int32_t> swallowed_;
};

}  // namespace fandeck
