// The CPU path's partial repaint. The canvas keeps the last frame, so a draw
// paints again only the damaged rectangles (the damage the GPU path uses,
// renderer/frame_damage.h), each with the canvas clipped to it: inside a
// rectangle that gives the bytes of a whole repaint, and outside one nothing
// that can differ. A window then uploads only what was painted.
#include <SDL.h>

#include "renderer/canvas.h"
#include "renderer/draw_list.h"
#include "renderer/fan_painter.h"
#include "renderer/frame_damage.h"
#include "renderer/overlay_painter.h"
#include "renderer/renderer.h"
#include "renderer/text.h"

namespace fandeck {

namespace {
constexpr std::size_t kMaxUnsent = 4096;  // rectangles; past this one upload of everything is cheaper
}  // namespace

void Renderer::draw_cpu(const Overlay* overlay) {
  if (!(options_.style == cpu_style_)) cpu_style_ = options_.style, ++cpu_scene_;
  describe_frame(cpu_damage_, *list_, overlay, options_.style, cpu_scene_, canvas_->width(), canvas_->height(),
                 nullptr);
  for (const Damage::Rect& r : cpu_damage_.rects()) {
    canvas_->set_clip({r.x0, r.y0, r.x1 - 1, r.y1 - 1});
    paint_fan(*canvas_, *text_, options_.style, *list_);
    if (overlay) paint_overlay(*canvas_, *text_, options_.style, *overlay);
    if (texture_ && !send_all_) unsent_.push_back(r);
  }
  if (unsent_.size() > kMaxUnsent) unsent_.clear(), send_all_ = true;  // drawn often, never presented
  canvas_->clear_clip();
}

bool Renderer::upload_cpu() {
  if (!texture_) return false;
  const SDL_Surface* s = canvas_->surface();
  if (send_all_) {
    unsent_.clear();
    if (SDL_UpdateTexture(texture_, nullptr, s->pixels, s->pitch) != 0) return false;
    send_all_ = false;
    return true;
  }
  for (const Damage::Rect& r : unsent_) {
    const SDL_Rect at{r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0};
    const auto* from = static_cast<const std::uint8_t*>(s->pixels) + r.y0 * s->pitch + r.x0 * 4;
    if (SDL_UpdateTexture(texture_, &at, from, s->pitch) != 0) return false;
  }
  unsent_.clear();
  return true;
}

}  // namespace fandeck
