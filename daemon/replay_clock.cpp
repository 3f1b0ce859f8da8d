#include "daemon/replay_clock.h"

namespace fandeck {

void tick_until(Recognizer& r, std::int64_t t_us, std::vector<Gesture>& out) {
  // Bounded: each tick consumes at least one deadline.
  for (int guard = 0; guard < 1000; ++guard) {
    auto d = r.next_deadline();
    if (!d || *d > t_us) return;
    r.tick(*d, out);
  }
}

std::vector<Gesture> recognise_all(Recognizer& r, const std::vector<TouchFrame>& frames) {
  std::vector<Gesture> out;
  for (const TouchFrame& f : frames) {
    tick_until(r, f.t_us, out);
    r.feed(f, out);
  }
  for (int guard = 0; guard < 1000; ++guard) {
    auto d = r.next_deadline();
    if (!d) break;
    r.tick(*d, out);
  }
  return out;
}

}  // namespace fandeck
