// Painting the debug overlay (touch points, gesture, fps, latency) on top.
#pragma once

#include <string>

#include "renderer/canvas.h"
#include "renderer/overlay.h"
#include "renderer/style.h"
#include "renderer/text.h"

namespace fandeck {

inline constexpr float kTouchRadiusPx = 26.0f;  // ring radius; the centre dot is opaque style.touch

void paint_overlay(Canvas& canvas, TextCache& text, const Style& style, const Overlay& overlay);

// The parts, also used to rasterise the GPU path's overlay layers.
void paint_touch(Canvas& canvas, TextCache& text, const Style& style, const OverlayTouch& t);
void paint_hud(Canvas& canvas, TextCache& text, const Overlay& o);
// The HUD's text, one string: it is redrawn only when this changes.
std::string hud_text(const Overlay& o);
inline constexpr int kTouchHalf = 64;  // paint_touch draws within this of the touch: the ring and its id
inline constexpr int kHudWidth = 640, kHudHeight = 100;  // the HUD lies within these, at the top left
inline constexpr std::size_t kMaxTouches = 64;  // more is bad input; drawing them all would only hide the fan

}  // namespace fandeck
