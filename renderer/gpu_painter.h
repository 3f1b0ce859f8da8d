// GpuPainter: draws a DrawList through an accelerated SDL_Renderer from
// cached layers (the background, untextured, as vertex colours); each blade, sub-blade
// and the cover once per catalogue entry, size and style (its body, outline
// and label; its soft shadow a separate layer shared by shapes of one size);
// the rivets once per radius. A frame is a handful of textured quads
// (SDL_RenderGeometry), blended as premultiplied alpha; a steady frame
// allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "renderer/damage.h"
#include "renderer/draw_list.h"
#include "renderer/layer.h"
#include "renderer/overlay.h"
#include "renderer/style.h"
#include "renderer/text.h"
#include "renderer/visibility.h"

#include <SDL_render.h>


namespace fandeck {

class GpuPainter {
 public:
  GpuPainter(SDL_Renderer* renderer, TextCache& text) : r_(renderer), text_(text) {}
  ~GpuPainter();
  GpuPainter(const GpuPainter&) = delete;
  GpuPainter& operator=(const GpuPainter&) = delete;

  // The frame onto the renderer's current target, w x h pixels: only what
  // differs from the frame drawn before (renderer/damage.h), all of it
  // after invalidate().
  void draw(const DrawList& list, const Overlay* overlay, const Style& style, int w, int h);
  // The target no longer holds the last frame (a new or reset texture, or
  // no persistent target at all).
  void invalidate() { damage_.invalidate(); }
  const Damage& damage() const { return damage_; }  // of the last draw
  // Layers built since creation (tests: a steady frame builds none).
  std::uint64_t layers_built() const { return built_; }

 private:
  void adopt_style(const Style& style);
  void draw_background(int w, int h);
  const Layer* body(const DrawItem& it);
  const Layer* shadow(const DrawItem& it);
  const Layer* rivet(float radius);
  const Layer* touch(int id);
  void draw_hud(const Overlay& o);
  void quad(const Layer& l, glm::vec2 at, glm::vec2 axis);
  void pieces(const Layer& l, glm::vec2 at, glm::vec2 axis, const std::vector<Convex>& parts);
  void cut(std::vector<Convex>& parts, std::size_t from);
  Layer make(int w, int h, glm::vec2 origin, glm::vec2 axis, const std::vector<std::uint32_t>& px);

  SDL_Renderer* r_;
  TextCache& text_;
  Style style_;
  bool style_set_ = false;
  LayerCache bodies_, shadows_, rivets_, touches_;
  SDL_Texture* hud_ = nullptr;
  int hud_w_ = 0, hud_h_ = 0;
  std::string hud_text_;  // what the HUD texture shows
  std::string hud_now_;   // what this frame's HUD says (describe_frame)
  std::unique_ptr<Canvas> hud_black_, hud_white_;  // scratch for the HUD, kept
  std::vector<std::uint32_t> pixels_;
  // Per frame, capacity kept: the shapes' opaque cores, the visible pieces, geometry.
  std::vector<Convex> inner_, parts_, scratch_, damaged_;
  Damage damage_;
  std::uint64_t style_epoch_ = 0;
  std::vector<SDL_Vertex> verts_;
  std::vector<int> indices_;
  std::uint64_t built_ = 0;
};

}  // namespace fandeck
