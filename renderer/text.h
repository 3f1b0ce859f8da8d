// Text: labels rasterised once by SDL2_ttf into alpha masks, cached, and
// composited at any rotation with bilinear sampling.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "renderer/blade_shape.h"
#include "renderer/canvas.h"
#include "renderer/font_path.h"

typedef struct _TTF_Font TTF_Font;

namespace fandeck {

struct TextMask {
  int w = 0, h = 0;                 // the text's size in pixels
  int ascent = 0;                   // baseline, from the top
  int advance = 0;                  // the width SDL_ttf measures for layout (TTF_SizeUTF8)
  // (w + 2) x (h + 2) coverage: the text with a transparent one-texel border,
  // so bilinear sampling needs no bounds checks.
  std::vector<std::uint8_t> alpha;
  std::uint8_t at(int x, int y) const {  // x in [-1, w], y in [-1, h]
    return alpha[static_cast<std::size_t>(y + 1) * (w + 2) + (x + 1)];
  }
};

class TextCache {
 public:
  explicit TextCache(FontFiles files);
  ~TextCache();
  TextCache(const TextCache&) = delete;
  TextCache& operator=(const TextCache&) = delete;

  bool available() const { return ttf_ready_ && !files_.regular.empty(); }
  const FontFiles& files() const { return files_; }

  // `text` at a pixel size, shortened with an ellipsis to at most max_width px
  // (no limit when max_width <= 0). nullptr when there is nothing to draw.
  // Valid until the next call.
  const TextMask* get(const std::string& text, int px, bool bold, int max_width);
  std::size_t mask_count() const { return masks_.size(); }  // masks held (bounded: a day's soak keeps it flat)

 private:
  TTF_Font* font(int px, bool bold);
  // The mask of `shown` in a face ("20r:"), rasterised on first use.
  const TextMask* render(const std::string& face, const std::string& shown, int px, bool bold);
  // `text` cut to fit max_width with an ellipsis; empty if nothing fits.
  std::string shorten(const std::string& text, int px, bool bold, int max_width);

  FontFiles files_;
  bool ttf_ready_ = false;
  std::map<std::pair<int, bool>, TTF_Font*> fonts_;
  std::unordered_map<std::string, TextMask> masks_;          // face + text as shown -> mask
  std::unordered_map<std::string, std::string> shortened_;  // face + room + text -> text as shown
};

// Composite mask m in colour c: its top-left corner at `origin`, its baseline
// along unit vector `dir` (y down, so "down" in the text is dir turned +90 deg).
// coverage(p) in [0, 1] scales each pixel (1 everywhere for no clipping).
template <class Coverage>
void draw_text(Canvas& canvas, const TextMask& m, glm::vec2 origin, glm::vec2 dir, Colour c,
               Coverage coverage) {
  const glm::vec2 down{-dir.y, dir.x};
  const glm::vec2 corners[4] = {origin, origin + dir * float(m.w), origin + down * float(m.h),
                                origin + dir * float(m.w) + down * float(m.h)};
  float x0 = corners[0].x, x1 = x0, y0 = corners[0].y, y1 = y0;
  for (const auto& k : corners) {
    x0 = std::min(x0, k.x), x1 = std::max(x1, k.x);
    y0 = std::min(y0, k.y), y1 = std::max(y1, k.y);
  }
  const PixelBox& in = canvas.clip();
  if (!(x1 >= in.x0 - 1 && y1 >= in.y0 - 1 && x0 <= in.x1 + 2 && y0 <= in.y1 + 2)) return;  // outside or NaN
  const int iy0 = static_cast<int>(std::max(static_cast<float>(in.y0), std::floor(y0) - 1));
  const int iy1 = static_cast<int>(std::min(static_cast<float>(in.y1), std::ceil(y1) + 1));
  const float bx0 = std::max(static_cast<float>(in.x0), std::floor(x0) - 1);
  const float bx1 = std::min(static_cast<float>(in.x1), std::ceil(x1) + 1);
  for (int y = iy0; y <= iy1; ++y) {
    // Only the pixels of this row that can touch the rotated rectangle.
    float lo = bx0, hi = bx1;
    const float py = y + 0.5f - origin.y;
    auto clip = [&](glm::vec2 axis, float from, float to) {  // from <= (p-origin).axis <= to
      if (std::abs(axis.x) < 1e-6f) {
        const float v = py * axis.y;
        if (v < from || v > to) hi = lo - 1;
        return;
      }
      float a = (from - py * axis.y) / axis.x + origin.x - 0.5f;
      float b = (to - py * axis.y) / axis.x + origin.x - 0.5f;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, std::floor(a)), hi = std::min(hi, std::ceil(b));
    };
    clip(dir, -0.5f, m.w + 0.5f);
    clip(down, -0.5f, m.h + 0.5f);
    if (!(lo <= hi)) continue;
    for (int x = static_cast<int>(lo); x <= static_cast<int>(hi); ++x) {
      const glm::vec2 p{x + 0.5f, y + 0.5f};
      const glm::vec2 q = p - origin;
      const float s = glm::dot(q, dir) - 0.5f, t = glm::dot(q, down) - 0.5f;
      if (!(s >= -1 && t >= -1 && s < m.w && t < m.h)) continue;
      const float fs = std::floor(s), ft = std::floor(t);
      const int i = static_cast<int>(fs), j = static_cast<int>(ft);
      const float a = s - fs, b = t - ft;
      const float v = (m.at(i, j) * (1 - a) + m.at(i + 1, j) * a) * (1 - b) +
                      (m.at(i, j + 1) * (1 - a) + m.at(i + 1, j + 1) * a) * b;
      if (v <= 0.5f) continue;
      canvas.blend(x, y, c, v / 255.0f * coverage(p));
    }
  }
}

}  // namespace fandeck
