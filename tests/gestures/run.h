// A recogniser plus everything it emitted, for the gesture tests.
#pragma once

#include <string>
#include <vector>

#include "gestures/recognizer.h"
#include "tests/gestures/synthetic_touch.h"

namespace fandeck::synthetic {

inline std::vector<std::string> types(const std::vector<Gesture>& gestures) {
  std::vector<std::string> out;
  for (const Gesture& g : gestures) out.emplace_back(to_string(g.type));
  return out;
}

inline BindingsOf binds(Bindings b) {
  return [b](int) { return b; };
}

inline Bindings all_but_double() {
  Bindings b;
  b.double_tap = false;
  return b;
}

struct Run {
  Recognizer r;
  std::vector<Gesture> all;

  explicit Run(RecognizerConfig config = {}, HitTest hit = {}, BindingsOf bindings = {})
      : r(config, std::move(hit), std::move(bindings)) {}
  explicit Run(Bindings b) : r({}, {}, binds(b)) {}

  std::vector<Gesture> feed(const TouchFrame& frame) {
    std::vector<Gesture> g = r.feed(frame);
    all.insert(all.end(), g.begin(), g.end());
    return g;
  }
  std::vector<Gesture> feed(double t_ms, std::vector<Contact> contacts) {
    return feed(frame_ms(t_ms, std::move(contacts)));
  }
  std::vector<Gesture> feed_all(const std::vector<TouchFrame>& frames) {
    std::vector<Gesture> out;
    for (const TouchFrame& f : frames) {
      std::vector<Gesture> g = feed(f);
      out.insert(out.end(), g.begin(), g.end());
    }
    return out;
  }
  std::vector<Gesture> tick(double t_ms) {
    std::vector<Gesture> g = r.tick(static_cast<std::int64_t>(t_ms * 1000));
    all.insert(all.end(), g.begin(), g.end());
    return g;
  }
  std::vector<std::string> types() const { return synthetic::types(all); }
  std::optional<GroupState> state(int part = 0) const { return r.state_of(part); }
};

}  // namespace fandeck::synthetic
