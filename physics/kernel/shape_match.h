// ShapeMatch: pull a body toward its rest shape (scaled), best-fit rotated
// and centred: rigid-ish bodies and morphing without per-pair rods.
#pragma once

#include <cmath>

#include "physics/constraint.h"

namespace fandeck {

struct ShapeMatch {
  static constexpr const char* kName = "ShapeMatch";
  std::int32_t body = 0;
  float scale = 1;
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const ShapeMatch& c, const Extent& e) {
  if (!e.has_body(c.body)) return "body out of range";
  if (!finite(c.scale)) return "scale not finite";
  return nullptr;
}

template <class V>
void links(const ShapeMatch& c, const Extent& e, V&& v) {
  const Body& B = e.body[c.body];
  for (int j = B.first; j < B.first + B.count; ++j) v.particle(j);
}

inline void project(ShapeMatch& c, const Solve& s) {
  const Body& B = s.bodies[c.body];
  const glm::vec2* rest = s.rest;
  auto mass = [&](int j) { return s.w[j] > 0 ? 1 / s.w[j] : 1e9f; };
  glm::vec2 xc{0, 0}, qc{0, 0};
  float M = 0;
  for (int j = B.first; j < B.first + B.count; ++j) {
    const float m = mass(j);
    xc += m * s.x[j];
    qc += m * rest[j];
    M += m;
  }
  xc /= M;
  qc /= M;
  // 2-D polar decomposition: the best rotation is the direction of
  // (sum m p.q, sum m q x p). No trigonometry.
  float a = 0, b = 0;
  for (int j = B.first; j < B.first + B.count; ++j) {
    const glm::vec2 p = s.x[j] - xc, q = rest[j] - qc;
    a += mass(j) * (p.x * q.x + p.y * q.y);
    b += mass(j) * (q.x * p.y - q.y * p.x);
  }
  const float len = std::sqrt(a * a + b * b);
  const float cs = len > 0 ? a / len : 1, sn = len > 0 ? b / len : 0;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  for (int j = B.first; j < B.first + B.count; ++j) {
    if (!(s.w[j] > 0)) continue;
    const glm::vec2 q = c.scale * (rest[j] - qc);
    const glm::vec2 g = xc + glm::vec2{cs * q.x - sn * q.y, sn * q.x + cs * q.y};
    const glm::vec2 C = s.x[j] - g, v = s.x[j] - s.xp[j];
    float lx = 0, ly = 0;
    s.x[j] += s.w[j] * glm::vec2{row(k, C.x, s.w[j], lx, v.x), row(k, C.y, s.w[j], ly, v.y)};
  }
}

}  // namespace fandeck
