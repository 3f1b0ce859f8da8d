// Canvas: the ARGB8888 software surface everything is rasterised into. Pure
// CPU, so the same snapshot gives the same bytes with no display or GPU.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "renderer/style.h"

struct SDL_Surface;

namespace fandeck {

struct Span {
  int x0 = 0, x1 = -1;  // inclusive pixel range; empty when x1 < x0
};

struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
  bool empty() const { return x1 < x0 || y1 < y0; }
};

// Pixels within r of centre c, clipped to w x h (empty for non-finite input).
inline PixelBox box_around(glm::vec2 c, float r, int w, int h) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(r)) return {};
  PixelBox b;
  b.x0 = static_cast<int>(std::floor(std::clamp(c.x - r, 0.0f, static_cast<float>(w))));
  b.y0 = static_cast<int>(std::floor(std::clamp(c.y - r, 0.0f, static_cast<float>(h))));
  b.x1 = static_cast<int>(std::ceil(std::clamp(c.x + r, -1.0f, static_cast<float>(w - 1))));
  b.y1 = static_cast<int>(std::ceil(std::clamp(c.y + r, -1.0f, static_cast<float>(h - 1))));
  return b;
}

inline constexpr std::uint32_t pack_rgb(Colour c) {
  return 0xFF000000u | (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
}
inline constexpr Colour unpack_rgb(std::uint32_t p) {
  return {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
          static_cast<std::uint8_t>(p)};
}
inline Colour mix(Colour a, Colour b, float t) {  // t in [0, 1]
  auto ch = [t](int x, int y) { return static_cast<std::uint8_t>(x + (y - x) * t + 0.5f); };
  return {ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b)};
}

class Canvas {
 public:
  // nullptr when the size is unusable or memory is short.
  static std::unique_ptr<Canvas> create(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint32_t* row(int y) { return rows_ + static_cast<std::ptrdiff_t>(y) * stride_; }
  const std::uint32_t* row(int y) const { return rows_ + static_cast<std::ptrdiff_t>(y) * stride_; }
  SDL_Surface* surface() const { return surface_; }

  // Painters touch only pixels inside the clip (the whole canvas unless
  // set): a partial repaint paints the frame once per damaged rectangle and
  // gets, inside it, the bytes of a whole repaint.
  void set_clip(PixelBox b) {
    clip_ = {std::max(b.x0, 0), std::max(b.y0, 0), std::min(b.x1, width_ - 1), std::min(b.y1, height_ - 1)};
  }
  void clear_clip() { clip_ = {0, 0, width_ - 1, height_ - 1}; }
  const PixelBox& clip() const { return clip_; }
  PixelBox clipped(PixelBox b) const {
    return {std::max(b.x0, clip_.x0), std::max(b.y0, clip_.y0), std::min(b.x1, clip_.x1), std::min(b.y1, clip_.y1)};
  }
  Span clipped(Span s) const { return {std::max(s.x0, clip_.x0), std::min(s.x1, clip_.x1)}; }

  // Blend colour c over pixel (x, y) with coverage a in [0, 1]; (x, y) in range.
  void blend(int x, int y, Colour c, float a) {
    std::uint32_t& p = row(y)[x];
    if (a >= 1.0f) { p = pack_rgb(c); return; }
    if (a <= 0.0f) return;
    const int k = static_cast<int>(a * 256.0f + 0.5f);
    const std::uint32_t d = p;
    const int r = static_cast<int>((d >> 16) & 0xFF), g = static_cast<int>((d >> 8) & 0xFF),
              b = static_cast<int>(d & 0xFF);
    p = 0xFF000000u | static_cast<std::uint32_t>(r + (((c.r - r) * k) >> 8)) << 16 |
        static_cast<std::uint32_t>(g + (((c.g - g) * k) >> 8)) << 8 |
        static_cast<std::uint32_t>(b + (((c.b - b) * k) >> 8));
  }

  void clear(std::uint32_t argb) {
    for (int y = clip_.y0; y <= clip_.y1; ++y) std::fill(row(y) + clip_.x0, row(y) + clip_.x1 + 1, argb);
  }

  // Vertical gradient with a vignette, dithered so dark ramps do not band.
  // Computed once per size and style, then copied each frame (in the clip).
  void paint_background(const Style& style);

 private:
  Canvas() = default;
  SDL_Surface* surface_ = nullptr;
  std::uint32_t* rows_ = nullptr;
  int width_ = 0, height_ = 0, stride_ = 0;
  PixelBox clip_;
  std::vector<std::uint32_t> background_;
  Style background_style_{};
  bool background_valid_ = false;
};

// The background's colour at (x, y) on a w x h screen, channels 0..255
// before dithering: the gradient times the vignette. The CPU path paints it
// per pixel (dithered), the GPU path as vertex colours.
struct BackgroundColour {
  float r, g, b;
};
BackgroundColour background_at(const Style& style, int w, int h, float x, float y);

// Fill the pixels of `box` where the signed distance sdf(x, y) (pixel centres,
// negative inside) is below zero, antialiased over one pixel.
template <class Sdf>
void fill_sdf(Canvas& canvas, PixelBox box, Sdf sdf, Colour c, float alpha) {
  box = canvas.clipped(box);
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) {
      const float d = sdf(x + 0.5f, y + 0.5f);
      if (d < 0.5f) canvas.blend(x, y, c, alpha * std::clamp(0.5f - d, 0.0f, 1.0f));
    }
}

}  // namespace fandeck
