#include "renderer/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <SDL.h>

namespace fandeck {

namespace {

constexpr int kMaxSide = 16384;

bool same_background(const Style& a, const Style& b) {
  return a.background_top == b.background_top && a.background_bottom == b.background_bottom &&
         a.vignette == b.vignette;
}

}  // namespace

std::unique_ptr<Canvas> Canvas::create(int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) return nullptr;
  SDL_Surface* s = SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_ARGB8888);
  if (!s) return nullptr;
  std::unique_ptr<Canvas> c(new Canvas());
  c->surface_ = s;
  c->rows_ = static_cast<std::uint32_t*>(s->pixels);
  c->width_ = width;
  c->height_ = height;
  c->stride_ = s->pitch / 4;
  return c;
}

Canvas::~Canvas() { SDL_FreeSurface(surface_); }

void Canvas::paint_background(const Style& style) {
  if (!background_valid_ || !same_background(style, background_style_)) {
    // 4x4 Bayer matrix, values centred on zero, in units of one 8-bit step.
    static constexpr float kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    background_.resize(static_cast<std::size_t>(width_) * height_);
    const float cx = width_ * 0.5f, cy = height_ * 0.42f;
    const float rmax2 = cx * cx + std::max(cy, height_ - cy) * std::max(cy, height_ - cy);
    for (int y = 0; y < height_; ++y) {
      const float t = height_ > 1 ? static_cast<float>(y) / (height_ - 1) : 0.0f;
      const float r0 = style.background_top.r + (style.background_bottom.r - style.background_top.r) * t;
      const float g0 = style.background_top.g + (style.background_bottom.g - style.background_top.g) * t;
      const float b0 = style.background_top.b + (style.background_bottom.b - style.background_top.b) * t;
      for (int x = 0; x < width_; ++x) {
        const float dx = x - cx, dy = y - cy;
        const float k = 1.0f - style.vignette * (dx * dx + dy * dy) / rmax2;
        const float dither = (kBayer[y & 3][x & 3] + 0.5f) / 16.0f;
        auto ch = [&](float v) {
          return static_cast<std::uint32_t>(std::clamp(v * k + dither, 0.0f, 255.0f));
        };
        background_[static_cast<std::size_t>(y) * width_ + x] =
            0xFF000000u | ch(r0) << 16 | ch(g0) << 8 | ch(b0);
      }
    }
    background_style_ = style;
    background_valid_ = true;
  }
  for (int y = 0; y < height_; ++y)
    std::memcpy(row(y), &background_[static_cast<std::size_t>(y) * width_],
                static_cast<std::size_t>(width_) * 4);
}

}  // namespace fandeck
