// bench-render --shade-costs: what llvmpipe (or whatever GL SDL opens) charges
// the GPU path for a piece, the figures behind ShadeCost (renderer/
// visibility.h): rotated textured strips of several widths (a block
// rasteriser shades the blocks along an edge whole, so thin strips cost more
// a pixel), a full-screen quad textured and flat, and batches of small
// triangles. Every figure is the fastest of several passes, each ended with
// glFinish.
#include "bench/render/shade_costs.h"

#include <SDL.h>

#include "renderer/layer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace fandeck::bench {

namespace {

constexpr int kW = 1920, kH = 1080;

struct Gl {
  SDL_Window* window = nullptr;
  SDL_Renderer* r = nullptr;
  SDL_Texture* target = nullptr;
  SDL_Texture* layer = nullptr;
  void (*finish)() = nullptr;
  ~Gl() {
    if (layer) SDL_DestroyTexture(layer);
    if (target) SDL_DestroyTexture(target);
    if (r) SDL_DestroyRenderer(r);
    if (window) SDL_DestroyWindow(window);
  }
};

// One draw of the geometry, the GL's work included: the fastest of nine, in ms.
double best_ms(Gl& g, SDL_Texture* texture, const std::vector<SDL_Vertex>& v, const std::vector<int>& idx) {
  double best = 1e9;
  for (int pass = 0; pass < 9; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    SDL_RenderGeometry(g.r, texture, v.data(), static_cast<int>(v.size()), idx.data(), static_cast<int>(idx.size()));
    SDL_RenderFlush(g.r);
    g.finish();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// Quads of w x len px turned by `angle`, tiled over the screen: ms, and the
// pixels they cover.
double draw_quads(Gl& g, float w, float len, float angle, bool textured, double* px) {
  std::vector<SDL_Vertex> v;
  std::vector<int> idx;
  const float c = std::cos(angle), s = std::sin(angle);
  double area = 0;
  for (float y = 0; y + w <= kH; y += w * 1.5f + 3)
    for (float x = 0; x + len <= kW; x += len + 40) {
      const int b = static_cast<int>(v.size());
      const float q[4][2] = {{0, 0}, {len, 0}, {len, w}, {0, w}};
      for (const auto& k : q)
        v.push_back({{x + c * k[0] - s * k[1] + 20, y + s * k[0] + c * k[1]}, {255, 255, 255, 255},
                     {k[0] / len, k[1] / w}});
      idx.insert(idx.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
      area += static_cast<double>(w) * len;
    }
  *px = area;
  return best_ms(g, textured ? g.layer : nullptr, v, idx);
}

// n triangles of a few pixels each: what one costs beyond its pixels.
double draw_triangles(Gl& g, int n) {
  std::vector<SDL_Vertex> v;
  std::vector<int> idx;
  for (int k = 0; k < n; ++k) {
    const float x = static_cast<float>((k * 53) % (kW - 8)), y = static_cast<float>((k * 17) % (kH - 8));
    const int b = static_cast<int>(v.size());
    v.push_back({{x, y}, {255, 255, 255, 255}, {0, 0}});
    v.push_back({{x + 4, y + 1.2f}, {255, 255, 255, 255}, {1, 0}});
    v.push_back({{x + 0.8f, y + 4}, {255, 255, 255, 255}, {0, 1}});
    idx.insert(idx.end(), {b, b + 1, b + 2});
  }
  return best_ms(g, g.layer, v, idx);
}

bool open(Gl& g, std::string* error) {
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) return *error = SDL_GetError(), false;
  g.window = SDL_CreateWindow("shade-costs", 0, 0, 16, 16, SDL_WINDOW_HIDDEN);
  if (g.window) g.r = SDL_CreateRenderer(g.window, -1, SDL_RENDERER_ACCELERATED);
  g.finish = reinterpret_cast<void (*)()>(SDL_GL_GetProcAddress("glFinish"));
  if (!g.r || !g.finish) return *error = std::string("no accelerated renderer: ") + SDL_GetError(), false;
  g.target = SDL_CreateTexture(g.r, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_TARGET, kW, kH);
  // A layer as the GPU path makes one: premultiplied, translucent, bilinear.
  g.layer = upload_layer(g.r, 320, 64, std::vector<std::uint32_t>(320 * 64, 0xC0603018u));
  if (!g.target || !g.layer) return *error = SDL_GetError(), false;
  SDL_SetRenderTarget(g.r, g.target);
  SDL_SetRenderDrawBlendMode(g.r, SDL_BLENDMODE_NONE);
  return true;
}

nlohmann::json measure() {
  Gl g;
  std::string error;
  if (!open(g, &error)) return {{"skipped", error}};
  SDL_RendererInfo info{};
  SDL_GetRendererInfo(g.r, &info);
  nlohmann::json strips = nlohmann::json::array();
  double thin = 0, wide = 0, px = 0;
  for (const float w : {3.0f, 6.0f, 12.0f, 24.0f, 48.0f}) {
    const double ns = draw_quads(g, w, 300, 0.3f, true, &px) * 1e6 / px;
    strips.push_back({{"width_px", w}, {"ns_per_px", ns}});
    if (w == 3.0f) thin = ns;
    if (w == 48.0f) wide = ns;
  }
  // Per pixel of a w px strip: a + 2 b / w (its two long edges), from 3 and 48 px.
  const double edge = (thin - wide) / (2.0 / 3 - 2.0 / 48), area = wide - 2 * edge / 48;
  const double textured = draw_quads(g, 540, 960, 0.3f, true, &px) * 1e6 / px;
  const double flat = draw_quads(g, 540, 960, 0.3f, false, &px) * 1e6 / px;
  const int n = 10000;
  const double tris = draw_triangles(g, n) * 1e6 / n;
  return {{"device", info.name ? info.name : "?"},
          {"strips", strips},
          {"fit", {{"ns_per_px", area}, {"ns_per_edge_px", edge}}},
          {"large_quad_ns_per_px", {{"textured_blended", textured}, {"flat", flat}}},
          {"ns_per_small_triangle", tris}};
}

}  // namespace

nlohmann::json shade_costs() {
  nlohmann::json out = measure();
  SDL_QuitSubSystem(SDL_INIT_VIDEO);  // after the renderer and its textures are gone
  return out;
}

}  // namespace fandeck::bench
