#include "renderer/gpu_painter.h"

#include <SDL.h>

#include <algorithm>
#include <cmath>

#include "renderer/fan_painter.h"
#include "renderer/frame_damage.h"
#include "renderer/overlay_painter.h"

namespace fandeck {

namespace {

constexpr float kPad = 2;           // texels around a shape: its antialiased edge and a clear border
constexpr float kQuant = 4;         // sizes are cached to a quarter pixel
constexpr int kBackgroundCells = 16;  // per side: the vignette's grid
// Shapes above an item that are cut out of it: in a fan the next few cover
// what is covered (and the cover, checked always); further ones rarely add.
constexpr std::size_t kLookAhead = 8;
// How far inside its edge a drawn shape is opaque, and so may hide what lies
// below: the layer's antialiased edge reaches half a pixel in, its bilinear
// sampling half a texel more, its quarter-pixel size an eighth more.
constexpr float kCoreDepth = 1.5f;
// What a piece costs llvmpipe here, in ns (`bench-render --shade-costs`:
// rotated strips 3 to 48 px wide and batches of small triangles, through
// SDL_RenderGeometry, timed with glFinish on this 2-core box): a textured,
// blended layer ~3.5 a pixel and 14-24 a pixel of edge (a 3 px strip costs
// 13-19 a pixel, a 48 px one 4.3), 450-850 a triangle; flat colour ~1.5 a
// pixel. Cuts by these halve the triangles of a bloomed fan at the same
// pixels; within those ranges the frame time does not move.
constexpr ShadeCost kLayerCost{3.7f, 13.8f, 450};
constexpr ShadeCost kBackgroundCost{1.3f, 13.8f, 300};

int quantise(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 16000.0f) * kQuant)); }

std::uint64_t shape_key(int wq, int lq) {
  return static_cast<std::uint64_t>(wq & 0xFFFFF) << 20 | static_cast<std::uint64_t>(lq & 0xFFFFF);
}

// A shape of the quantised size in a layer's own frame: origin at `origin`,
// axis along +x or, when flipped, -x (so its label reads the other way).
BladeShape local_shape(int wq, int lq, float ratio, glm::vec2 origin, bool flipped) {
  BladeSnapshot b;
  b.pivot = origin;
  b.tip = origin + glm::vec2{flipped ? -1.0f : 1.0f, 0} * (lq / kQuant);
  b.angle_deg = flipped ? 180 : 0;
  b.width_px = wq / kQuant;
  return *BladeShape::from(b, ratio);
}

// Where layer_quad puts `l`'s texture.
Convex quad_polygon(const Layer& l, glm::vec2 at, glm::vec2 axis) {
  SDL_Vertex v[4];
  layer_quad(l, at, axis, v);
  Convex c;
  c.n = 4;
  for (int i = 0; i < 4; ++i) c.v[i] = {v[i].position.x, v[i].position.y};
  c.finish();
  return c;
}

}  // namespace

GpuPainter::~GpuPainter() {
  bodies_.clear(), shadows_.clear(), rivets_.clear(), touches_.clear();
  if (hud_) SDL_DestroyTexture(hud_);
}

void GpuPainter::adopt_style(const Style& style) {
  if (style_set_ && style == style_) return;
  bodies_.clear(), shadows_.clear(), rivets_.clear(), touches_.clear();
  hud_text_.clear();
  style_ = style;
  style_set_ = true;
  ++style_epoch_;  // the background may differ: Damage repaints everything
}

Layer GpuPainter::make(int w, int h, glm::vec2 origin, glm::vec2 axis, const std::vector<std::uint32_t>& px) {
  ++built_;
  Layer l;
  l.texture = upload_layer(r_, w, h, px);
  l.w = w, l.h = h, l.origin = origin, l.axis = axis;
  return l;
}

// The background as vertex colours (no texture: texels are what a software
// GL pays most for), only where it is damaged and no opaque shape will cover it. Each visible
// piece is cut by a grid fine enough that interpolating the vignette's
// quadratic across a cell is off by under a tenth of a level.
void GpuPainter::draw_background(int w, int h) {
  const float fw = static_cast<float>(w), fh = static_cast<float>(h);
  parts_.clear();
  for (const Damage::Rect& r : damage_.rects())
    parts_.push_back(box_polygon({static_cast<float>(r.x0), static_cast<float>(r.y0)},
                                 {static_cast<float>(r.x1), static_cast<float>(r.y1)}));
  for (const Convex& q : inner_) subtract(parts_, q, scratch_, 256 + damage_.rects().size(), &kBackgroundCost);
  verts_.clear(), indices_.clear();
  const glm::vec2 cell{fw / kBackgroundCells, fh / kBackgroundCells};
  auto colour = [&](glm::vec2 p) {
    const BackgroundColour c = background_at(style_, w, h, p.x, p.y);
    auto ch = [](float v) { return static_cast<Uint8>(std::lround(std::clamp(v, 0.0f, 255.0f))); };
    return SDL_Color{ch(c.r), ch(c.g), ch(c.b), 255};
  };
  for (const Convex& piece : parts_) {
    const int x0 = static_cast<int>(piece.lo.x / cell.x), x1 = static_cast<int>(std::ceil(piece.hi.x / cell.x));
    const int y0 = static_cast<int>(piece.lo.y / cell.y), y1 = static_cast<int>(std::ceil(piece.hi.y / cell.y));
    for (int gy = std::max(y0, 0); gy < std::min(y1, kBackgroundCells); ++gy)
      for (int gx = std::max(x0, 0); gx < std::min(x1, kBackgroundCells); ++gx) {
        const glm::vec2 lo{gx * cell.x, gy * cell.y};
        const Convex c = clip_box(piece, lo, lo + cell);
        const int base = static_cast<int>(verts_.size());
        for (int i = 0; i < c.n; ++i) {
          verts_.push_back({{c.v[i].x, c.v[i].y}, colour(c.v[i]), {0, 0}});
          if (i >= 2) indices_.insert(indices_.end(), {base, base + i - 1, base + i});
        }
      }
  }
  SDL_SetRenderDrawBlendMode(r_, SDL_BLENDMODE_NONE);
  if (!indices_.empty())
    SDL_RenderGeometry(r_, nullptr, verts_.data(), static_cast<int>(verts_.size()), indices_.data(),
                       static_cast<int>(indices_.size()));
}

const Layer* GpuPainter::body(const DrawItem& it) {
  const int wq = quantise(it.shape.tip_width()), lq = quantise(it.shape.length());
  // As paint_label decides; the layer is then painted reading along its own +x.
  const glm::vec2 a = it.shape.axis(), rr = style_.reading_right;
  const bool flipped = a.x * rr.x + a.y * rr.y < -1e-4f;
  const Colour fill = item_fill(style_, it);
  const std::uint32_t colour = pack_rgb(fill);
  const std::uint64_t key = shape_key(wq, lq) << 24 ^ static_cast<std::uint64_t>(it.blade->id & 0x3FFFFF) << 2 ^
                            (it.cover ? 2u : 0u) ^ (flipped ? 1u : 0u);
  if (Layer* l = bodies_.find(key); l && l->colour == colour && l->label == it.blade->label)
    return l->texture ? l : nullptr;
  const float r = it.shape.radius(), len = lq / kQuant, half = wq / kQuant / 2;
  const int w = static_cast<int>(std::ceil(len + r + 2 * kPad)), h = static_cast<int>(std::ceil(2 * (half + kPad)));
  const glm::vec2 origin{flipped ? w - (r + kPad) : r + kPad, h / 2.0f};
  const BladeShape s = local_shape(wq, lq, style_.pivot_width_ratio, origin, flipped);
  const Rim rim{style_.cover_rim_inset_px, style_.cover_rim, style_.cover_rim_alpha};
  Style local = style_;
  local.reading_right = {1, 0};
  bake_premultiplied(w, h, [&](Canvas& c) {
    paint_body(c, s, fill, local, it.cover ? &rim : nullptr);
    paint_label(c, text_, local, s, it.blade->label, fill, it.cover);
  }, pixels_);
  Layer l = make(w, h, origin, s.axis(), pixels_);
  l.colour = colour, l.label = it.blade->label;
  Layer& put = bodies_.put(key, std::move(l));
  return put.texture ? &put : nullptr;
}

const Layer* GpuPainter::shadow(const DrawItem& it) {
  if (style_.shadow_alpha <= 0) return nullptr;
  const int wq = quantise(it.shape.tip_width()), lq = quantise(it.shape.length());
  const std::uint64_t key = shape_key(wq, lq);
  if (Layer* l = shadows_.find(key)) return l->texture ? l : nullptr;
  const float blur = std::max(style_.shadow_blur_px, 0.5f);
  const float r = it.shape.radius(), len = lq / kQuant, half = wq / kQuant / 2, pad = blur + kPad;
  const int w = static_cast<int>(std::ceil(len + r + 2 * pad)), h = static_cast<int>(std::ceil(2 * (half + pad)));
  const glm::vec2 origin{r + pad, h / 2.0f};
  const BladeShape s = local_shape(wq, lq, style_.pivot_width_ratio, origin, false);
  pixels_.assign(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // As paint_shadow: full strength deep inside, fading over +-blur.
      const float d = s.distance({x + 0.5f, y + 0.5f});
      if (d >= blur) continue;
      const float t = std::clamp((d + blur) / (2 * blur), 0.0f, 1.0f);
      const float a = style_.shadow_alpha * (1 - t * t * (3 - 2 * t));
      pixels_[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint32_t>(std::lround(a * 255)) << 24;
    }
  Layer& put = shadows_.put(key, make(w, h, origin, {1, 0}, pixels_));
  // Nearest texels: a quarter cheaper on llvmpipe than bilinear, and the
  // blur's steepest slope (~9 levels a pixel) keeps the error under 5 levels.
  if (put.texture) SDL_SetTextureScaleMode(put.texture, SDL_ScaleModeNearest);
  return put.texture ? &put : nullptr;
}

const Layer* GpuPainter::rivet(float radius) {
  const std::uint64_t key = static_cast<std::uint64_t>(std::lround(radius * 8));
  if (Layer* l = rivets_.find(key)) return l->texture ? l : nullptr;
  const int half = static_cast<int>(std::ceil(radius + 6));
  const glm::vec2 origin{static_cast<float>(half), static_cast<float>(half)};
  bake_premultiplied(2 * half, 2 * half, [&](Canvas& c) { paint_rivet(c, style_, Rivet{origin, radius}); }, pixels_);
  Layer& put = rivets_.put(key, make(2 * half, 2 * half, origin, {1, 0}, pixels_));
  return put.texture ? &put : nullptr;
}

const Layer* GpuPainter::touch(int id) {
  const std::uint64_t key = static_cast<std::uint32_t>(id);
  if (Layer* l = touches_.find(key)) return l->texture ? l : nullptr;
  const glm::vec2 origin{static_cast<float>(kTouchHalf), static_cast<float>(kTouchHalf)};
  bake_premultiplied(2 * kTouchHalf, 2 * kTouchHalf,
                     [&](Canvas& c) { paint_touch(c, text_, style_, OverlayTouch{id, origin}); }, pixels_);
  Layer& put = touches_.put(key, make(2 * kTouchHalf, 2 * kTouchHalf, origin, {1, 0}, pixels_));
  return put.texture ? &put : nullptr;
}

void GpuPainter::draw_hud(const Overlay& o) {
  if (!hud_) {
    hud_ = SDL_CreateTexture(r_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING, kHudWidth, kHudHeight);
    if (!hud_) return;
    SDL_SetTextureBlendMode(hud_, static_cast<SDL_BlendMode>(premultiplied_blend()));
    hud_text_.clear();
  }
  if (hud_now_ != hud_text_) {  // redrawn when a number changes, not every frame
    if (!hud_black_) hud_black_ = Canvas::create(kHudWidth, kHudHeight), hud_white_ = Canvas::create(kHudWidth, kHudHeight);
    if (!hud_black_ || !hud_white_) return;
    bake_premultiplied(*hud_black_, *hud_white_, [&](Canvas& c) { paint_hud(c, text_, o); }, pixels_);
    SDL_UpdateTexture(hud_, nullptr, pixels_.data(), kHudWidth * 4);
    hud_text_ = hud_now_;
  }
  Layer view;  // the streaming texture seen as a layer, for pieces(); owns nothing
  view.texture = hud_, view.w = kHudWidth, view.h = kHudHeight;
  quad(view, {0, 0}, {1, 0});
  view.texture = nullptr;
}

// `parts` of layer `l` (placed with its origin at `at`, axis along `axis`),
// as far as they lie in the damage.
void GpuPainter::pieces(const Layer& l, glm::vec2 at, glm::vec2 axis, const std::vector<Convex>& parts) {
  const glm::vec2 normal{-axis.y, axis.x}, ln{-l.axis.y, l.axis.x};
  const glm::vec2 size{static_cast<float>(l.w), static_cast<float>(l.h)};
  verts_.clear(), indices_.clear();
  damaged_.clear();
  for (const Convex& c : parts) damage_.clip(c, damaged_);
  for (const Convex& c : damaged_) {
    const int base = static_cast<int>(verts_.size());
    for (int i = 0; i < c.n; ++i) {
      const glm::vec2 d = c.v[i] - at;
      const float u = d.x * axis.x + d.y * axis.y, v = d.x * normal.x + d.y * normal.y;
      const glm::vec2 t = (l.origin + l.axis * u + ln * v) / size;
      verts_.push_back({{c.v[i].x, c.v[i].y}, {255, 255, 255, 255}, {t.x, t.y}});
      if (i >= 2) indices_.insert(indices_.end(), {base, base + i - 1, base + i});
    }
  }
  if (!indices_.empty())
    SDL_RenderGeometry(r_, l.texture, verts_.data(), static_cast<int>(verts_.size()), indices_.data(),
                       static_cast<int>(indices_.size()));
}

void GpuPainter::quad(const Layer& l, glm::vec2 at, glm::vec2 axis) {
  parts_.assign(1, quad_polygon(l, at, axis));
  pieces(l, at, axis, parts_);
}

// What the shapes above item `from` (and the cover, always last) leave of `parts`.
void GpuPainter::cut(std::vector<Convex>& parts, std::size_t from) {
  const std::size_t n = inner_.size();
  for (std::size_t j = from; j < n && j < from + kLookAhead; ++j) subtract(parts, inner_[j], scratch_, 64, &kLayerCost);
  if (n > 0 && from + kLookAhead < n) subtract(parts, inner_[n - 1], scratch_, 64, &kLayerCost);
}

void GpuPainter::draw(const DrawList& list, const Overlay* overlay, const Style& style, int w, int h) {
  adopt_style(style);
  describe_frame(damage_, list, overlay, style_, style_epoch_, w, h, &hud_now_);
  if (damage_.none()) return;  // the target already holds this frame
  const auto& items = list.items();
  inner_.clear();
  for (const DrawItem& it : items) inner_.push_back(inner_polygon(it.shape, kCoreDepth));
  draw_background(w, h);
  const float blur = std::max(style_.shadow_blur_px, 0.5f);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const DrawItem& it = items[i];
    const Convex reach = outer_polygon(it.shape, it.shape.radius() + blur, style_.shadow_offset);
    const Convex outline = outer_polygon(it.shape, it.shape.radius() + 1);
    if (!damage_.touches(reach) && !damage_.touches(outline)) continue;
    if (const Layer* s = shadow(it)) {  // under its own body too
      parts_.assign(1, reach);
      cut(parts_, i);
      pieces(*s, it.shape.pivot() + style_.shadow_offset, it.shape.axis(), parts_);
    }
    if (const Layer* b = body(it)) {
      parts_.assign(1, outline);
      cut(parts_, i + 1);
      pieces(*b, it.shape.pivot(), it.shape.axis(), parts_);
    }
  }
  for (const Rivet& k : list.rivets())
    if (const Layer* l = rivet(k.radius)) quad(*l, k.at, {1, 0});
  if (!overlay) return;
  std::size_t n = 0;
  for (const OverlayTouch& t : overlay->touches) {
    if (++n > kMaxTouches || !std::isfinite(t.pos.x) || !std::isfinite(t.pos.y)) break;
    if (const Layer* l = touch(t.id)) quad(*l, t.pos, {1, 0});
  }
  draw_hud(*overlay);
}

}  // namespace fandeck
