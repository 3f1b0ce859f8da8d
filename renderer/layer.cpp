#include "renderer/layer.h"

#include <SDL.h>

#include <algorithm>

namespace fandeck {

void bake_premultiplied(int w, int h, const std::function<void(Canvas&)>& paint, std::vector<std::uint32_t>& out) {
  auto black = Canvas::create(w, h), white = Canvas::create(w, h);
  if (!black || !white) {
    out.assign(static_cast<std::size_t>(std::max(w, 0)) * std::max(h, 0), 0);
    return;
  }
  bake_premultiplied(*black, *white, paint, out);
}

void bake_premultiplied(Canvas& black, Canvas& white, const std::function<void(Canvas&)>& paint,
                        std::vector<std::uint32_t>& out) {
  const int w = black.width(), h = black.height();
  out.resize(static_cast<std::size_t>(w) * h);
  black.clear(0xFF000000u);
  white.clear(0xFFFFFFFFu);
  paint(black);
  paint(white);
  for (int y = 0; y < h; ++y) {
    const std::uint32_t* b = black.row(y);
    const std::uint32_t* wh = white.row(y);
    for (int x = 0; x < w; ++x) {
      // Over black a pixel is a*c; over white a*c + (1-a)*255, per channel.
      int sum = 0;
      for (int k = 0; k < 24; k += 8) sum += static_cast<int>((wh[x] >> k) & 0xFF) - static_cast<int>((b[x] >> k) & 0xFF);
      const int a = std::clamp(255 - (sum + 1) / 3, 0, 255);
      std::uint32_t p = static_cast<std::uint32_t>(a) << 24;
      for (int k = 0; k < 24; k += 8)
        p |= static_cast<std::uint32_t>(std::min(static_cast<int>((b[x] >> k) & 0xFF), a)) << k;
      out[static_cast<std::size_t>(y) * w + x] = p;
    }
  }
}

int premultiplied_blend() {
  return SDL_ComposeCustomBlendMode(SDL_BLENDFACTOR_ONE, SDL_BLENDFACTOR_ONE_MINUS_SRC_ALPHA, SDL_BLENDOPERATION_ADD,
                                    SDL_BLENDFACTOR_ONE, SDL_BLENDFACTOR_ONE_MINUS_SRC_ALPHA, SDL_BLENDOPERATION_ADD);
}

SDL_Texture* upload_layer(SDL_Renderer* r, int w, int h, const std::vector<std::uint32_t>& pixels) {
  if (w <= 0 || h <= 0 || pixels.size() < static_cast<std::size_t>(w) * h) return nullptr;
  SDL_Texture* t = SDL_CreateTexture(r, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STATIC, w, h);
  if (!t) return nullptr;
  SDL_UpdateTexture(t, nullptr, pixels.data(), w * 4);
  SDL_SetTextureBlendMode(t, static_cast<SDL_BlendMode>(premultiplied_blend()));
  SDL_SetTextureScaleMode(t, SDL_ScaleModeLinear);
  return t;
}

void layer_quad(const Layer& l, glm::vec2 at, glm::vec2 axis, SDL_Vertex* out) {
  const glm::vec2 normal{-axis.y, axis.x};
  const glm::vec2 ln{-l.axis.y, l.axis.x};
  const glm::vec2 corners[4] = {{0, 0}, {static_cast<float>(l.w), 0},
                                {static_cast<float>(l.w), static_cast<float>(l.h)}, {0, static_cast<float>(l.h)}};
  for (int i = 0; i < 4; ++i) {
    const glm::vec2 d = corners[i] - l.origin;
    const float u = d.x * l.axis.x + d.y * l.axis.y, v = d.x * ln.x + d.y * ln.y;
    const glm::vec2 p = at + axis * u + normal * v;
    out[i].position = {p.x, p.y};
    out[i].color = {255, 255, 255, 255};
    out[i].tex_coord = {corners[i].x / static_cast<float>(l.w), corners[i].y / static_cast<float>(l.h)};
  }
}

Layer* LayerCache::find(std::uint64_t key) {
  auto it = map_.find(key);
  return it == map_.end() ? nullptr : &it->second;
}

Layer& LayerCache::put(std::uint64_t key, Layer layer) {
  if (map_.size() >= limit_) clear();
  auto [it, fresh] = map_.try_emplace(key);
  if (!fresh && it->second.texture) SDL_DestroyTexture(it->second.texture);
  it->second = std::move(layer);
  return it->second;
}

void LayerCache::clear() {
  for (auto& [k, l] : map_)
    if (l.texture) SDL_DestroyTexture(l.texture);
  map_.clear();
}

}  // namespace fandeck
