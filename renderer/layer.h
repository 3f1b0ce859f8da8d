// Layers: shapes rasterised once on the CPU into premultiplied-alpha GPU
// textures, then drawn every frame as transformed quads (the raster cache of
// Core Animation or Flutter). A layer is painted by the very painter the CPU
// path uses, in the shape's own frame, so both paths draw the same picture.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/vec2.hpp>

#include "renderer/canvas.h"

struct SDL_Renderer;
struct SDL_Texture;
struct SDL_Vertex;

namespace fandeck {

struct Layer {
  SDL_Texture* texture = nullptr;
  int w = 0, h = 0;
  // The shape's frame inside the texture (texel units): where its origin
  // lies and which way its axis points ((1, 0) or (-1, 0)).
  glm::vec2 origin{0, 0};
  glm::vec2 axis{1, 0};
  std::string label;                  // what it was drawn for, checked on each hit
  std::uint32_t colour = 0;
};

// Paints `paint` once over opaque black and once over opaque white; the two
// give each pixel's coverage and premultiplied colour exactly (the painter
// blends linearly), so any Canvas painter can make a transparent layer.
void bake_premultiplied(int w, int h, const std::function<void(Canvas&)>& paint, std::vector<std::uint32_t>& out);
// The same into two scratch canvases of the layer's size (no allocation).
void bake_premultiplied(Canvas& black, Canvas& white, const std::function<void(Canvas&)>& paint,
                        std::vector<std::uint32_t>& out);

// A static texture from premultiplied ARGB pixels, blended as premultiplied
// alpha and sampled bilinearly. nullptr on failure.
SDL_Texture* upload_layer(SDL_Renderer* r, int w, int h, const std::vector<std::uint32_t>& pixels);

// The premultiplied "over" blend mode.
int premultiplied_blend();

// Four vertices mapping layer `l` so that its frame's origin lands on `at`
// with its axis along world `axis` (unit).
void layer_quad(const Layer& l, glm::vec2 at, glm::vec2 axis, SDL_Vertex* out);

// Layers by key; rebuilt when the caller finds an entry stale. Cleared
// whole when it grows past `limit` (a catalogue change or a resize storm).
class LayerCache {
 public:
  explicit LayerCache(std::size_t limit = 1024) : limit_(limit) {}
  ~LayerCache() { clear(); }
  LayerCache(const LayerCache&) = delete;
  LayerCache& operator=(const LayerCache&) = delete;

  Layer* find(std::uint64_t key);
  Layer& put(std::uint64_t key, Layer layer);  // takes the texture
  void clear();
  std::size_t size() const { return map_.size(); }

 private:
  std::size_t limit_;
  std::unordered_map<std::uint64_t, Layer> map_;
};

}  // namespace fandeck
