// Frames per second through gestures::Recognizer for any frame stream: a
// synthetic session now, a decoded trace once daemon/ reads them.
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include "gestures/recognizer.h"

namespace fandeck {

struct Throughput {
  double frames_per_s = 0;
  std::size_t frames = 0;    // per pass
  std::size_t gestures = 0;  // per pass
  int passes = 0;
};

// Replays `frames` through a fresh recogniser per pass until at least
// `min_seconds` of wall time has passed (at least one pass), then ticks
// past the last frame so pending timeouts are counted too.
inline Throughput measure_throughput(const std::vector<TouchFrame>& frames, const RecognizerConfig& config = {},
                                     HitTest hit_test = {}, BindingsOf bindings = {}, double min_seconds = 0.5) {
  using clock = std::chrono::steady_clock;
  Throughput result;
  result.frames = frames.size();
  std::vector<Gesture> out;
  out.reserve(1024);
  const auto start = clock::now();
  double elapsed = 0;
  do {
    Recognizer recognizer(config, hit_test, bindings);
    std::size_t gestures = 0;
    for (const TouchFrame& frame : frames) {
      out.clear();
      recognizer.feed(frame, out);
      gestures += out.size();
    }
    if (!frames.empty()) {
      out.clear();
      recognizer.tick(frames.back().t_us + 10'000'000, out);
      gestures += out.size();
    }
    result.gestures = gestures;
    ++result.passes;
    elapsed = std::chrono::duration<double>(clock::now() - start).count();
  } while (elapsed < min_seconds);
  result.frames_per_s = elapsed > 0 ? static_cast<double>(result.frames) * result.passes / elapsed : 0;
  return result;
}

}  // namespace fandeck
