#include "renderer/overlay_painter.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace fandeck {

namespace {

constexpr Colour kBlack{0, 0, 0};
constexpr Colour kWhite{255, 255, 255};
constexpr int kHudPx = 15;

auto always(glm::vec2) { return 1.0f; }

// Text with a one-pixel dark shadow so it reads over any blade.
void shadowed_text(Canvas& canvas, const TextMask& m, glm::vec2 at, Colour c) {
  draw_text(canvas, m, at + glm::vec2{1, 1}, {1, 0}, kBlack, [](glm::vec2) { return 0.7f; });
  draw_text(canvas, m, at, {1, 0}, c, always);
}

std::string number(double v, const char* fmt) {
  if (!std::isfinite(v) || v < 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

}  // namespace

void paint_touch(Canvas& canvas, TextCache& text, const Style& style, const OverlayTouch& t) {
  const int w = canvas.width(), h = canvas.height();
  const glm::vec2 c = t.pos;
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return;
  const float r = kTouchRadiusPx;
  auto dist = [c](float x, float y) { return std::hypot(x - c.x, y - c.y); };
  fill_sdf(canvas, box_around(c, r + 1, w, h), [&](float x, float y) { return dist(x, y) - r; }, kWhite, 0.14f);
  fill_sdf(canvas, box_around(c, r + 3, w, h),
           [&](float x, float y) { return std::abs(dist(x, y) - r) - 1.25f; }, style.touch, 1);
  fill_sdf(canvas, box_around(c, 6, w, h), [&](float x, float y) { return dist(x, y) - 4.5f; }, style.touch, 1);
  if (const TextMask* m = text.get(std::to_string(t.id), kHudPx, true, 0))
    shadowed_text(canvas, *m, glm::round(c + glm::vec2{r * 0.72f, -r * 0.72f - m->h}), style.touch);
}

void paint_hud(Canvas& canvas, TextCache& text, const Overlay& o) {
  const std::string lines[3] = {"fps " + number(o.fps, "%.1f"),
                                "latency " + number(o.latency_ms, "%.1f") +
                                    (o.latency_p99_ms >= 0 ? " / p99 " + number(o.latency_p99_ms, "%.1f") : "") + " ms",
                                "gesture " + (o.gesture.empty() ? std::string("-") : o.gesture)};
  const TextMask* masks[3];
  int width = 0;
  for (int i = 0; i < 3; ++i) {
    masks[i] = text.get(lines[i], kHudPx, false, 600);
    if (masks[i]) width = std::max(width, masks[i]->w);
  }
  const float pad = 10, line = kHudPx * 1.45f;
  const glm::vec2 lo{12, 12}, hi{12 + pad * 2 + std::max(width, 120), 12 + pad * 2 + line * 3 - 4};
  const glm::vec2 mid = (lo + hi) / 2.0f, half = (hi - lo) / 2.0f;
  const float corner = 8;
  auto panel = [&](float x, float y) {
    const float qx = std::abs(x - mid.x) - half.x + corner, qy = std::abs(y - mid.y) - half.y + corner;
    return std::hypot(std::max(qx, 0.0f), std::max(qy, 0.0f)) + std::min(std::max(qx, qy), 0.0f) - corner;
  };
  fill_sdf(canvas, box_around(mid, std::max(half.x, half.y) + 2, canvas.width(), canvas.height()), panel,
           kBlack, 0.55f);
  for (int i = 0; i < 3; ++i)
    if (masks[i]) draw_text(canvas, *masks[i], glm::round(lo + glm::vec2{pad, pad - 2 + line * i}), {1, 0},
                            Colour{235, 238, 242}, always);
}

std::string hud_text(const Overlay& o) {
  return number(o.fps, "%.1f") + "|" + number(o.latency_ms, "%.1f") + "|" + number(o.latency_p99_ms, "%.1f") + "|" +
         o.gesture;
}

void paint_overlay(Canvas& canvas, TextCache& text, const Style& style, const Overlay& overlay) {
  std::size_t n = 0;
  for (const auto& t : overlay.touches) {
    if (++n > kMaxTouches) break;
    paint_touch(canvas, text, style, t);
  }
  paint_hud(canvas, text, overlay);
}

}  // namespace fandeck
