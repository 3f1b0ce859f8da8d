#include "daemon/binding.h"

#include <algorithm>

namespace fandeck {

int part_code(const Part& p) {
  switch (p.kind) {
    case Part::Kind::cover: return 0;
    case Part::Kind::blade: return 1 + p.blade;
    case Part::Kind::sub_blade: return 1000 * (1 + p.blade) + p.sub;
    default: return -1;
  }
}

Part part_of(int code) {
  if (code == 0) return {Part::Kind::cover, -1, -1};
  if (code >= 1000) return {Part::Kind::sub_blade, code / 1000 - 1, code % 1000};
  if (code >= 1) return {Part::Kind::blade, code - 1, -1};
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

void Binding::track(const Contact& c, glm::vec2 p, int part, std::int64_t t) {
  if (c.state == ContactState::up) {
    auto it = contacts_.find(c.id);
    if (it != contacts_.end() && it->second.holding) fan_.finger_end(c.id, p, {0, 0}, t);
    contacts_.erase(c.id);
    return;
  }
  Touch& touch = contacts_[c.id];
  if (c.state == ContactState::down) touch.part = part;
  touch.at = p;
}

void Binding::hold_cover(std::int32_t id, Touch& touch, std::int64_t t) {
  if (touch.holding) return;
  touch.holding = fan_.finger_begin(id, part_of(0), touch.at, t);
}

void Binding::apply(const Gesture& g, glm::vec2 screen, std::int64_t t) {
  const Part part = part_of(g.part);
  const glm::vec2 at{static_cast<float>(g.nx * screen.x), static_cast<float>(g.ny * screen.y)};
  const glm::vec2 from{static_cast<float>(g.nx0 * screen.x), static_cast<float>(g.ny0 * screen.y)};
  const glm::vec2 velocity{static_cast<float>(g.vnx_s * screen.x), static_cast<float>(g.vny_s * screen.y)};
  const std::int32_t lead = g.contacts.empty() ? -1 : g.contacts.front();
  switch (g.type) {
    case GestureType::drag_begin:
      // A blade pulled while a finger rests on the cover: that finger now
      // holds the cover, which is what lets the blade tear off.
      if (part.kind == Part::Kind::blade)
        for (auto& [id, touch] : contacts_)
          if (touch.part == 0 && id != lead) hold_cover(id, touch, t);
      // Grab where the finger landed, then follow it to where it is now.
      if (auto it = contacts_.find(lead); it != contacts_.end() && it->second.holding) it->second.holding = false;
      fan_.finger_begin(lead, part, from, t);
      fan_.finger_move(lead, at, t);
      break;
    case GestureType::drag_move:
      fan_.finger_move(lead, at, t);
      break;
    case GestureType::drag_end:
      fan_.finger_end(lead, at, velocity, t);
      break;
    case GestureType::cancel:
      for (std::int32_t id : g.contacts) {
        fan_.finger_end(id, at, {0, 0}, t);
        if (auto it = contacts_.find(id); it != contacts_.end()) it->second.holding = false;
      }
      if (!pair_.empty()) {
        pair_.clear();
        fan_.set_lock(false, t);
      }
      break;
    case GestureType::tap:
      fan_.tap(part, t);
      break;
    case GestureType::double_tap:
      if (part.kind == Part::Kind::blade) fan_.reorient(part.blade, t);
      break;
    case GestureType::long_press:
      // Not when the finger is holding the cover for a blade being torn off.
      if (part.kind == Part::Kind::cover) {
        auto it = contacts_.find(lead);
        if (it == contacts_.end() || !it->second.holding) fan_.set_grid(!fan_.grid(), t);
      }
      break;
    case GestureType::hold2_begin:
      if (part.kind != Part::Kind::cover) break;
      fan_.set_lock(true, t);
      pair_.assign(g.contacts.begin(), g.contacts.begin() + std::min<std::ptrdiff_t>(2, std::ssize(g.contacts)));
      // Both fingers grip the cover: moving and turning the pair moves and
      // turns the locked fan.
      for (std::int32_t id : pair_)
        if (auto it = contacts_.find(id); it != contacts_.end()) hold_cover(id, it->second, t);
      break;
    case GestureType::hold2_end:
      for (std::int32_t id : pair_)
        if (auto it = contacts_.find(id); it != contacts_.end() && it->second.holding) {
          fan_.finger_end(id, it->second.at, {0, 0}, t);
          it->second.holding = false;
        }
      if (!pair_.empty()) fan_.set_lock(false, t);
      pair_.clear();
      break;
    case GestureType::flick:       // the release velocity already went with drag_end
    case GestureType::hold2_move:  // the holding fingers are moved in frame()
      break;
  }
}

void Binding::frame(std::int64_t t) {
  for (auto& [id, touch] : contacts_)
    if (touch.holding) fan_.finger_move(id, touch.at, t);
}

}  // namespace fandeck
