#include "renderer/damage.h"

#include <algorithm>
#include <cmath>

namespace fandeck {

namespace {

int floor_div(float v, int d) { return static_cast<int>(std::floor(v / static_cast<float>(d))); }

}  // namespace

void Damage::begin(int w, int h, std::uint64_t scene) {
  if (w != w_ || h != h_ || scene != scene_) valid_ = false;
  w_ = std::max(w, 0), h_ = std::max(h, 0), scene_ = scene;
  cols_ = (w_ + kTile - 1) / kTile, rows_ = (h_ + kTile - 1) / kTile;
  now_.clear();
}

void Damage::add(std::uint64_t print, const Convex& extent) {
  Print p{print};
  p << extent.n;
  for (int i = 0; i < extent.n; ++i) p << extent.v[i];
  now_.push_back({p.h, extent});
}

// Every tile a pixel of `e` (grown by a pixel: antialiased edges) can lie in.
void Damage::mark(const Convex& e) {
  if (e.empty() || !std::isfinite(e.lo.x) || !std::isfinite(e.lo.y) || !std::isfinite(e.hi.x) ||
      !std::isfinite(e.hi.y))
    return;
  const int r0 = std::max(floor_div(e.lo.y - 1, kTile), 0), r1 = std::min(floor_div(e.hi.y + 1, kTile), rows_ - 1);
  for (int r = r0; r <= r1; ++r) {
    const float y0 = static_cast<float>(r * kTile) - 1, y1 = static_cast<float>((r + 1) * kTile) + 1;
    const Convex band = clip_box(e, {e.lo.x - 1, y0}, {e.hi.x + 1, y1});
    // A sliver (finish() empties it) still marks the row over the box's span.
    const float lo = band.empty() ? e.lo.x : band.lo.x, hi = band.empty() ? e.hi.x : band.hi.x;
    const int c0 = std::max(floor_div(lo - 1, kTile), 0), c1 = std::min(floor_div(hi + 1, kTile), cols_ - 1);
    for (int c = c0; c <= c1; ++c) tiles_[static_cast<std::size_t>(r) * cols_ + c] = 1;
  }
}

void Damage::finish() {
  rects_.clear();
  full_ = !valid_;
  if (full_) {
    if (w_ > 0 && h_ > 0) rects_.push_back({0, 0, w_, h_});
  } else {
    tiles_.assign(static_cast<std::size_t>(cols_) * rows_, 0);
    const std::size_t n = std::max(now_.size(), last_.size());
    for (std::size_t i = 0; i < n; ++i) {
      const bool had = i < last_.size(), has = i < now_.size();
      if (had && has && last_[i].print == now_[i].print) continue;
      if (had) mark(last_[i].extent);
      if (has) mark(now_[i].extent);
    }
    join();
  }
  last_.swap(now_);
  valid_ = true;
}

// Runs of marked tiles per row, stacked into one rectangle while a run
// repeats in the next row.
void Damage::join() {
  std::int64_t marked = 0;
  open_.clear();
  for (int r = 0; r < rows_; ++r) {
    next_.clear();
    const int y0 = r * kTile, y1 = std::min((r + 1) * kTile, h_);
    for (int c = 0; c < cols_;) {
      if (!tiles_[static_cast<std::size_t>(r) * cols_ + c]) {
        ++c;
        continue;
      }
      int e = c;
      while (e < cols_ && tiles_[static_cast<std::size_t>(r) * cols_ + e]) ++e;
      marked += e - c;
      const int x0 = c * kTile, x1 = std::min(e * kTile, w_);
      std::size_t at = rects_.size();
      for (std::size_t k : open_)
        if (rects_[k].x0 == x0 && rects_[k].x1 == x1) at = k;
      if (at == rects_.size()) rects_.push_back({x0, y0, x1, y1});
      rects_[at].y1 = y1;
      next_.push_back(at);
      c = e;
    }
    open_.swap(next_);
  }
  full_ = marked > 0 && marked == static_cast<std::int64_t>(cols_) * rows_;
  if (full_) rects_.assign(1, {0, 0, w_, h_});
}

std::int64_t Damage::area() const {
  std::int64_t a = 0;
  for (const Rect& r : rects_) a += static_cast<std::int64_t>(r.x1 - r.x0) * (r.y1 - r.y0);
  return a;
}

bool Damage::touches(const Convex& p) const {
  if (p.empty()) return false;
  if (full_) return true;
  for (const Rect& r : rects_)
    if (p.hi.x > r.x0 && p.lo.x < r.x1 && p.hi.y > r.y0 && p.lo.y < r.y1) return true;
  return false;
}

void Damage::clip(const Convex& p, std::vector<Convex>& out) const {
  if (p.empty()) return;
  if (full_) {
    out.push_back(p);
    return;
  }
  for (const Rect& r : rects_) {
    const glm::vec2 lo{static_cast<float>(r.x0), static_cast<float>(r.y0)};
    const glm::vec2 hi{static_cast<float>(r.x1), static_cast<float>(r.y1)};
    if (p.hi.x <= lo.x || p.lo.x >= hi.x || p.hi.y <= lo.y || p.lo.y >= hi.y) continue;
    if (p.lo.x >= lo.x && p.hi.x <= hi.x && p.lo.y >= lo.y && p.hi.y <= hi.y) {
      out.push_back(p);  // the rectangles are disjoint: no other holds any of it
      return;
    }
    Convex c = clip_box(p, lo, hi);
    if (!c.empty()) out.push_back(c);
  }
}

}  // namespace fandeck
