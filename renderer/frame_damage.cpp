#include "renderer/frame_damage.h"

#include <algorithm>
#include <cmath>

#include "renderer/canvas.h"
#include "renderer/fan_painter.h"
#include "renderer/overlay_painter.h"

namespace fandeck {

void describe_frame(Damage& damage, const DrawList& list, const Overlay* overlay, const Style& style,
                    std::uint64_t scene, int w, int h, std::string* hud) {
  damage.begin(w, h, scene);
  const float blur = std::max(style.shadow_blur_px, 0.5f);
  for (const DrawItem& it : list.items()) {
    const BladeShape& s = it.shape;
    Print p;
    p << it.blade->id << s.pivot() << s.axis() << s.length() << s.tip_width() << s.radius() << it.cover
      << pack_rgb(item_fill(style, it));
    p.bytes(it.blade->label.data(), it.blade->label.size());
    if (style.shadow_alpha > 0) damage.add(p.h, outer_polygon(s, s.radius() + blur + 1, style.shadow_offset));
    damage.add(p.h, outer_polygon(s, s.radius() + 2));
  }
  for (const Rivet& k : list.rivets()) {
    const float half = std::ceil(k.radius + 6) + 1;
    damage.add((Print{} << k.at << k.radius).h, box_polygon(k.at - half, k.at + half));
  }
  if (overlay) {
    std::size_t n = 0;
    for (const OverlayTouch& t : overlay->touches) {
      if (++n > kMaxTouches || !std::isfinite(t.pos.x) || !std::isfinite(t.pos.y)) break;
      const float half = kTouchHalf + 1;
      damage.add((Print{} << t.id << t.pos).h, box_polygon(t.pos - half, t.pos + half));
    }
    std::string text = hud_text(*overlay);
    damage.add(Print{}.bytes(text.data(), text.size()).h, box_polygon({0, 0}, {kHudWidth, kHudHeight}));
    if (hud) *hud = std::move(text);
  }
  damage.finish();
}

}  // namespace fandeck
