// Painting the debug overlay (touch points, gesture, fps, latency) on top.
#pragma once

#include "renderer/canvas.h"
#include "renderer/overlay.h"
#include "renderer/style.h"
#include "renderer/text.h"

namespace fandeck {

inline constexpr float kTouchRadiusPx = 26.0f;  // ring radius; the centre dot is opaque style.touch

void paint_overlay(Canvas& canvas, TextCache& text, const Style& style, const Overlay& overlay);

}  // namespace fandeck
