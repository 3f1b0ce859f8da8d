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
  c->clear_clip();
  return c;
}

Canvas::~Canvas() { SDL_FreeSurface(surface_); }

BackgroundColour background_at(const Style& style, int w, int h, float x, float y) {
  const float cx = w * 0.5f, cy = h * 0.42f;
  const float ry = std::max(cy, h - cy), rmax2 = cx * cx + ry * ry;
  const float t = h > 1 ? y / (h - 1) : 0.0f;
  const float dx = x - cx, dy = y - cy;
  const float k = 1.0f - style.vignette * (dx * dx + dy * dy) / rmax2;
  auto ramp = [&](std::uint8_t top, std::uint8_t bottom) { return (top + (bottom - top) * t) * k; };
  return {ramp(style.background_top.r, style.background_bottom.r), ramp(style.background_top.g, style.background_bottom.g),
          ramp(style.background_top.b, style.background_bottom.b)};
}

void Canvas::paint_background(const Style& style) {
  if (!background_valid_ || !same_background(style, background_style_)) {
    // 4x4 Bayer matrix, values centred on zero, in units of one 8-bit step.
    static constexpr float kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    background_.resize(static_cast<std::size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const BackgroundColour c = background_at(style, width_, height_, static_cast<float>(x), static_cast<float>(y));
        const float dither = (kBayer[y & 3][x & 3] + 0.5f) / 16.0f;
        auto ch = [&](float v) { return static_cast<std::uint32_t>(std::clamp(v + dither, 0.0f, 255.0f)); };
        background_[static_cast<std::size_t>(y) * width_ + x] = 0xFF000000u | ch(c.r) << 16 | ch(c.g) << 8 | ch(c.b);
      }
    background_style_ = style;
    background_valid_ = true;
  }
  for (int y = clip_.y0; y <= clip_.y1; ++y)
    std::memcpy(row(y) + clip_.x0, &background_[static_cast<std::size_t>(y) * width_ + clip_.x0],
                static_cast<std::size_t>(clip_.x1 - clip_.x0 + 1) * 4);
}

}  // namespace fandeck
