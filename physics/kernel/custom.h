// Custom: your own constraint, a function called in order each iteration
// with the per-iteration share k of its stiffness. A world holding an
// enabled custom constraint never sleeps (it may move anything). Example:
//
//   // Keep particle `p` within `radius` of `centre` (a soft circular fence).
//   struct Fence { int p; glm::vec2 centre; float radius; };
//   void fence(World& w, void* user, float k) {
//     auto& f = *static_cast<Fence*>(user);
//     glm::vec2 d = w.x(f.p) - f.centre;
//     float l = glm::length(d);
//     if (l > f.radius) w.set_position(f.p, w.x(f.p) - k * (l - f.radius) / l * d);
//   }
//   Fence f{tip, {400, 300}, 250};
//   world.add(Custom{.fn = fence, .user = &f}, Stiffness::settle(0.2f));
#pragma once

#include "physics/constraint.h"

namespace fandeck {

using CustomFn = void (*)(World& world, void* user, float k);

struct Custom {
  static constexpr const char* kName = "Custom";
  CustomFn fn = nullptr;
  void* user = nullptr;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const Custom& c, const Extent&) { return c.fn ? nullptr : "no function"; }

template <class V>
void links(const Custom&, const Extent&, V&& v) {
  v.everything();
}

inline void project(Custom& c, const Solve& s) { c.fn(*s.world, c.user, s.k[c.head.stiffness].k); }

}  // namespace fandeck
