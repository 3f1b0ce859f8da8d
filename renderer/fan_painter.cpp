#include "renderer/fan_painter.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "renderer/blade_shape.h"

namespace fandeck {

namespace {

constexpr Colour kBlack{0, 0, 0};

Colour to_rgb(const std::array<std::uint8_t, 3>& c) { return {c[0], c[1], c[2]}; }

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

double luminance(Colour c) {
  auto lin = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

}  // namespace

// The shadow of `shape`, except where the shape's own body will cover it.
void paint_shadow(Canvas& canvas, const BladeShape& shape, const Style& style) {
  if (style.shadow_alpha <= 0) return;
  const BladeShape s = shape.moved(style.shadow_offset);
  const float blur = std::max(style.shadow_blur_px, 0.5f);
  const PixelBox box = canvas.clipped(s.bounds(blur, canvas.width(), canvas.height()));
  for (int y = box.y0; y <= box.y1; ++y) {
    const Span sp = canvas.clipped(s.span(y, blur, canvas.width()));
    const Span hidden = canvas.clipped(shape.core(y, 0.5f, canvas.width()));
    const Span solid = s.core(y, blur, canvas.width());  // full shadow strength, no distance needed
    for (int x = sp.x0; x <= sp.x1; ++x) {
      if (x == hidden.x0 && hidden.x1 >= hidden.x0) {
        x = hidden.x1;
        continue;
      }
      if (x >= solid.x0 && x <= solid.x1) {
        canvas.blend(x, y, kBlack, style.shadow_alpha);
        continue;
      }
      const float d = s.distance({x + 0.5f, y + 0.5f});
      if (d >= blur) continue;
      canvas.blend(x, y, kBlack, style.shadow_alpha * (1 - smoothstep(-blur, blur, d)));
    }
  }
}

void paint_body(Canvas& canvas, const BladeShape& s, Colour fill, const Style& style, const Rim* rim) {
  // Blades get a dark edge; the cover a trim in its rim colour, which also
  // reads against a dark background.
  const Colour edge = rim ? mix(fill, rim->colour, rim->alpha * 0.8f)
                       : mix(fill, kBlack, std::clamp(style.outline_alpha, 0.0f, 1.0f));
  const float band = std::max(style.outline_px, 0.0f);
  // Pixels this deep are plain fill: written in one go, no distance needed.
  const float solid = rim ? rim->inset + 1.5f : band + 0.5f;
  const std::uint32_t packed = pack_rgb(fill);
  const PixelBox box = canvas.clipped(s.bounds(1, canvas.width(), canvas.height()));
  for (int y = box.y0; y <= box.y1; ++y) {
    const Span sp = canvas.clipped(s.span(y, 1, canvas.width()));
    const Span core = canvas.clipped(s.core(y, solid, canvas.width()));
    for (int x = sp.x0; x <= sp.x1; ++x) {
      if (x == core.x0 && core.x1 >= core.x0) {
        std::fill(canvas.row(y) + core.x0, canvas.row(y) + core.x1 + 1, packed);
        x = core.x1;
        continue;
      }
      const float d = s.distance({x + 0.5f, y + 0.5f});
      if (d >= 0.5f) continue;
      Colour c = fill;
      if (rim) {
        const float t = std::clamp(1.0f - std::abs(d + rim->inset), 0.0f, 1.0f);
        if (t > 0) c = mix(c, rim->colour, t * rim->alpha);
      }
      const float m = band > 0 ? std::clamp(d + band + 0.5f, 0.0f, 1.0f) : 0.0f;
      if (m > 0) c = mix(c, edge, m);
      canvas.blend(x, y, c, std::clamp(0.5f - d, 0.0f, 1.0f));
    }
  }
}

// The label along the blade's axis, ending near the tip, centred across the
// blade, turned half a turn when the blade points left (for the viewer:
// Style::reading_right) so it never reads upside down, shortened with an ellipsis where the taper gets too narrow.
void paint_label(Canvas& canvas, TextCache& text, const Style& style, const BladeShape& s,
                 const std::string& label, Colour fill, bool title) {
  const Colour colour = title ? title_colour(style, fill) : label_colour(style, fill);
  if (label.empty() || !text.available()) return;
  const float w = s.tip_width();
  const float want = w * (title ? style.title_size_ratio : style.label_size_ratio);
  if (want < style.label_min_px * 0.75f) return;  // too thin to carry text
  const int px = static_cast<int>(std::lround(std::clamp(want, style.label_min_px, style.label_max_px)));

  const float len = s.length();
  const float u_end = len - std::max(s.radius(), 0.22f * w);
  // Nearest the pivot the text may reach: where the blade is 1.25 em wide,
  // and clear of the rivet.
  float u_min = s.radius() * 1.6f;
  const float need = 1.25f * px;
  if (s.width_at(len) < need) return;
  for (float u = u_min; u < u_end; u += 2.0f) {
    if (s.width_at(u) >= need) { u_min = u; break; }
  }
  const float room = u_end - u_min;
  if (room < px) return;
  // Room rounded down to 8 px so a blade whose length changes a little keeps
  // hitting the same cached text.
  const TextMask* m = text.get(label, px, title, static_cast<int>(room) / 8 * 8);
  if (!m) return;

  const float u_centre = title ? (u_min + u_end) / 2 : u_end - m->w / 2.0f;
  const glm::vec2 centre = s.pivot() + s.axis() * u_centre;
  const glm::vec2 a = s.axis();
  const bool flipped = a.x * style.reading_right.x + a.y * style.reading_right.y < -1e-4f;
  const glm::vec2 dir = flipped ? -s.axis() : s.axis();
  const glm::vec2 down{-dir.y, dir.x};
  // Centre the capitals' middle (about 0.36 em above the baseline) on the axis.
  const glm::vec2 origin = centre - dir * (m->w / 2.0f) - down * (m->ascent - 0.36f * px);
  draw_text(canvas, *m, origin, dir, colour, [&s](glm::vec2 p) {
    return std::clamp(-s.distance(p) - 1.0f, 0.0f, 1.0f);  // never spills past the edge
  });
}

void paint_rivet(Canvas& canvas, const Style& style, const Rivet& k) {
  const int w = canvas.width(), h = canvas.height();
  const glm::vec2 c = k.at;
  auto circle = [](glm::vec2 o, float r) {
    return [o, r](float x, float y) { return std::hypot(x - o.x, y - o.y) - r; };
  };
  fill_sdf(canvas, box_around(c + glm::vec2{1, 1.5f}, k.radius + 3, w, h),
           circle(c + glm::vec2{1, 1.5f}, k.radius + 1), kBlack, 0.35f);
  fill_sdf(canvas, box_around(c, k.radius + 1, w, h), circle(c, k.radius), mix(style.rivet, kBlack, 0.45f), 1);
  fill_sdf(canvas, box_around(c, k.radius, w, h), circle(c, k.radius - 1.2f), style.rivet, 1);
  const glm::vec2 hl = c - glm::vec2{k.radius, k.radius} * 0.3f;
  fill_sdf(canvas, box_around(hl, k.radius * 0.4f + 1, w, h), circle(hl, k.radius * 0.35f),
           Colour{255, 255, 255}, 0.55f);
}

double contrast_ratio(Colour a, Colour b) {
  const double la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Colour label_colour(const Style& style, Colour fill) {
  return contrast_ratio(style.text_dark, fill) >= contrast_ratio(style.text_light, fill) ? style.text_dark
                                                                                          : style.text_light;
}

Colour title_colour(const Style& style, Colour cover) {
  return contrast_ratio(style.cover_rim, cover) >= 4.5 ? style.cover_rim : label_colour(style, cover);
}

Colour cover_fill(const Style& style, Colour rgb) {
  return mix(kBlack, rgb, std::clamp(style.cover_shade, 0.0f, 1.0f));
}

void paint_fan(Canvas& canvas, TextCache& text, const Style& style, const DrawList& list) {
  canvas.paint_background(style);
  const Rim rim{style.cover_rim_inset_px, style.cover_rim, style.cover_rim_alpha};
  const float blur = std::max(style.shadow_blur_px, 0.5f);
  const int w = canvas.width(), h = canvas.height();
  for (const DrawItem& it : list.items()) {
    // Outside the clip (a partial repaint's rectangle): nothing to paint.
    if (canvas.clipped(it.shape.bounds(1, w, h)).empty() &&
        canvas.clipped(it.shape.moved(style.shadow_offset).bounds(blur, w, h)).empty())
      continue;
    const Colour fill = item_fill(style, it);
    paint_shadow(canvas, it.shape, style);
    paint_body(canvas, it.shape, fill, style, it.cover ? &rim : nullptr);
    paint_label(canvas, text, style, it.shape, it.blade->label, fill, it.cover);
  }
  for (const auto& k : list.rivets()) paint_rivet(canvas, style, k);
}

Colour item_fill(const Style& style, const DrawItem& it) {
  const Colour own = to_rgb(it.blade->rgb);
  return it.cover ? cover_fill(style, own) : own;
}

}  // namespace fandeck
