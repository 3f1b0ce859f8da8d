#include "daemon/binding.h"

namespace fandeck {

int part_code(const FanPart& p) {
  switch (p.kind) {
    case FanPart::Kind::cover: return 0;
    case FanPart::Kind::blade: return 1 + p.blade;
    case FanPart::Kind::sub_blade: return 1000 * (1 + p.blade) + p.sub;
    default: return -1;
  }
}

FanPart part_of(int code) {
  if (code == 0) return FanPart::cover_part();
  if (code >= 1000) return FanPart::sub_blade_part(code / 1000 - 1, code % 1000);
  if (code >= 1) return FanPart::blade_part(code - 1);
  return {};
}

Bindings bindings_of(int code) {
  Bindings b = Bindings::none();
  if (code < 0) return b;  // the empty table binds nothing
  b.drag = b.flick = true;
  if (code == 0) {  // cover: taps at once (no double-tap binding), lock, grid
    b.tap = b.long_press = b.hold2 = true;
  } else if (code < 1000) {  // category blade: bloom, re-orient
    b.tap = b.double_tap = true;
  }
  return b;
}

void Binding::track(std::int32_t id, glm::vec2 p, bool lifted) {
  if (lifted)
    contacts_.erase(id);
  else
    contacts_[id] = p;
}

void Binding::apply(const Gesture& g, glm::vec2 screen) {
  const FanPart part = part_of(g.part);
  const glm::vec2 at{static_cast<float>(g.nx * screen.x), static_cast<float>(g.ny * screen.y)};
  const glm::vec2 from{static_cast<float>(g.nx0 * screen.x), static_cast<float>(g.ny0 * screen.y)};
  const glm::vec2 velocity{static_cast<float>(g.vnx_s * screen.x), static_cast<float>(g.vny_s * screen.y)};
  const std::int32_t lead = g.contacts.empty() ? -1 : g.contacts.front();
  switch (g.type) {
    case GestureType::drag_begin:
      // Grab where the finger landed, then follow it to where it is now.
      fan_.finger_begin(lead, part, from);
      fan_.finger_move(lead, at);
      break;
    case GestureType::drag_move:
      fan_.finger_move(lead, at);
      break;
    case GestureType::drag_end:
      fan_.finger_end(lead, velocity);
      break;
    case GestureType::cancel:
      for (std::int32_t id : g.contacts) fan_.finger_end(id, {0, 0});
      if (!pair_.empty()) {
        pair_.clear();
        fan_.lock(false);
      }
      break;
    case GestureType::tap:
      fan_.tap(part);
      break;
    case GestureType::double_tap:
      if (part.kind == FanPart::Kind::blade) fan_.reorient(part.blade);
      break;
    case GestureType::long_press:
      if (part.kind == FanPart::Kind::cover) fan_.grid(!fan_.snapshot().grid);
      break;
    case GestureType::hold2_begin:
      if (part.kind != FanPart::Kind::cover) break;
      fan_.lock(true);
      pair_.assign(g.contacts.begin(), g.contacts.begin() + std::min<std::size_t>(2, g.contacts.size()));
      for (std::int32_t id : pair_)
        if (auto it = contacts_.find(id); it != contacts_.end()) fan_.finger_begin(id, part, it->second);
      break;
    case GestureType::hold2_end:
      for (std::int32_t id : pair_) fan_.finger_end(id, {0, 0});
      if (!pair_.empty()) fan_.lock(false);
      pair_.clear();
      break;
    case GestureType::flick:      // the release velocity already went with drag_end
    case GestureType::hold2_move: // the pair's fingers are moved in frame()
      break;
  }
}

void Binding::frame(std::size_t fingers_on_cover) {
  for (std::int32_t id : pair_)
    if (auto it = contacts_.find(id); it != contacts_.end()) fan_.finger_move(id, it->second);
  fan_.cover_held(fingers_on_cover > 0);
}

}  // namespace fandeck
