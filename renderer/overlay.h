// Overlay: the optional debug layer drawn over the fan. Plain data filled by
// the daemon each frame; the renderer only reads it.
#pragma once

#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace fandeck {

struct OverlayTouch {
  int id = 0;              // tracking id shown next to the point
  glm::vec2 pos{0, 0};     // screen pixels, y down (same space as the snapshot)
};

struct Overlay {
  std::vector<OverlayTouch> touches;
  std::string gesture;     // current gesture name; empty shows "-"
  double fps = -1;         // negative: unknown, shown as "-"
  double latency_ms = -1;      // input-to-present latency, p50 (ms); negative: unknown
  double latency_p99_ms = -1;  // and its p99; negative: not shown
};

}  // namespace fandeck
