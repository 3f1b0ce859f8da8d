// What a frame draws, as Damage (renderer/damage.h) sees it: every drawn
// thing in draw order (each shape's shadow and body, the rivets, the
// overlay's touches and HUD) with its print and extent. One description for
// both paths, so the CPU and the GPU repaint the same pixels.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/damage.h"
#include "renderer/draw_list.h"
#include "renderer/overlay.h"
#include "renderer/style.h"

namespace fandeck {

// Describes the frame to `damage` and finishes it. `scene` changes whenever
// something paints every pixel differently (the style, the background);
// `hud` receives the HUD's text when there is an overlay.
void describe_frame(Damage& damage, const DrawList& list, const Overlay* overlay, const Style& style,
                    std::uint64_t scene, int w, int h, std::string* hud);

}  // namespace fandeck
