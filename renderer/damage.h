// Damage: which pixels a frame must repaint, from what changed since the
// frame before (the partial repaint of compositors: Core Animation's dirty
// regions, Flutter's partial repaint). The GPU path keeps its frame in a
// target texture that lives between frames, so only damaged pixels are drawn
// again: a leafed blade repaints its own sliver, an unchanged frame nothing.
//
// A frame is described as a sequence of drawn things in draw order, each with
// a print (a hash of every input of its pixels: geometry, colour, label, ...)
// and an extent (a convex polygon holding every pixel it can touch, its
// shadow included). A pixel's colour depends only on the things whose extent
// holds it, in order; so when the sequences differ only at some positions,
// the old and new extents at those positions hold every pixel that can
// change. The extents are marked on a grid of kTile-pixel tiles (llvmpipe's
// own tile size), and the marked tiles are joined into disjoint rectangles.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/visibility.h"

namespace fandeck {

class Damage {
 public:
  static constexpr int kTile = 64;

  // A new frame of w x h pixels; `scene` hashes what paints every pixel
  // (the background's style): a change of size or scene damages everything.
  void begin(int w, int h, std::uint64_t scene);
  // The next drawn thing, in draw order.
  void add(std::uint64_t print, const Convex& extent);
  // Compares with the last frame; rects() then holds the damage.
  void finish();
  // The target's pixels are lost (a new texture, a reset): repaint all next frame.
  void invalidate() { valid_ = false; }

  bool none() const { return rects_.empty(); }
  bool full() const { return full_; }
  // Disjoint, tile-aligned, clipped to the frame.
  struct Rect {
    int x0, y0, x1, y1;
  };
  const std::vector<Rect>& rects() const { return rects_; }
  std::int64_t area() const;  // pixels repainted
  bool touches(const Convex& p) const;  // some of p's box lies in the damage
  // The parts of `p` inside the damage, appended to `out` (p itself when it
  // lies inside one rectangle or everything is damaged).
  void clip(const Convex& p, std::vector<Convex>& out) const;

 private:
  struct Thing {
    std::uint64_t print;
    Convex extent;
  };
  void mark(const Convex& extent);
  void join();

  int w_ = 0, h_ = 0, cols_ = 0, rows_ = 0;
  std::uint64_t scene_ = 0;
  bool valid_ = false, full_ = true;
  std::vector<Thing> last_, now_;
  std::vector<std::uint8_t> tiles_;
  std::vector<Rect> rects_;
  std::vector<std::size_t> open_, next_;  // join(): rectangles the row above left open
};

// FNV-1a over raw bytes: prints for Damage::add.
struct Print {
  std::uint64_t h = 1469598103934665603ull;
  template <class T>
  Print& operator<<(const T& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof(T); ++i) h = (h ^ p[i]) * 1099511628211ull;
    return *this;
  }
  Print& bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return *this;
  }
};

}  // namespace fandeck
