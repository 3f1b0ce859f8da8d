#include "renderer/visibility.h"

#include <algorithm>
#include <cmath>

namespace fandeck {

namespace {

// The part of `p` where dot(a, x) <= c.
Convex clip(const Convex& p, glm::vec2 a, float c) {
  Convex out;
  for (int i = 0; i < p.n; ++i) {
    const glm::vec2 s = p.v[i], e = p.v[(i + 1) % p.n];
    const float ds = a.x * s.x + a.y * s.y - c, de = a.x * e.x + a.y * e.y - c;
    if (ds <= 0 && out.n < Convex::kMax) out.v[out.n++] = s;
    if ((ds < 0 && de > 0) || (ds > 0 && de < 0)) {
      const float t = ds / (ds - de);
      if (out.n < Convex::kMax) out.v[out.n++] = s + (e - s) * t;
    }
  }
  out.finish();
  return out;
}

bool disjoint(const Convex& a, const Convex& b) {
  return a.hi.x <= b.lo.x || b.hi.x <= a.lo.x || a.hi.y <= b.lo.y || b.hi.y <= a.lo.y;
}

// Local (u along the axis, v along the normal) to world.
struct Frame {
  glm::vec2 o, axis, normal;
  glm::vec2 operator()(float u, float v) const { return o + axis * u + normal * v; }
};

}  // namespace

Convex box_polygon(glm::vec2 lo, glm::vec2 hi) {
  Convex c;
  c.n = 4;
  c.v = {lo, glm::vec2{hi.x, lo.y}, hi, glm::vec2{lo.x, hi.y}};
  c.finish();
  return c;
}

void Convex::finish() {
  if (n == 0) return;
  lo = hi = v[0];
  for (int i = 1; i < n; ++i) lo = glm::min(lo, v[i]), hi = glm::max(hi, v[i]);
  // Slivers thinner than a hundredth of a pixel shade nothing.
  if (hi.x - lo.x < 0.01f || hi.y - lo.y < 0.01f) n = 0;
}

float Convex::area() const {
  float twice = 0;
  for (int i = 0; i < n; ++i) {
    const glm::vec2 p = v[i], q = v[(i + 1) % n];
    twice += p.x * q.y - p.y * q.x;
  }
  return std::abs(twice) / 2;
}

float Convex::perimeter() const {
  float sum = 0;
  for (int i = 0; i < n; ++i) {
    const glm::vec2 d = v[(i + 1) % n] - v[i];
    sum += std::sqrt(d.x * d.x + d.y * d.y);
  }
  return sum;
}

Convex clip_box(const Convex& p, glm::vec2 lo, glm::vec2 hi) {
  Convex c = clip(p, {1, 0}, hi.x);
  c = clip(c, {-1, 0}, -lo.x);
  c = clip(c, {0, 1}, hi.y);
  return clip(c, {0, -1}, -lo.y);
}

Convex outer_polygon(const BladeShape& s, float reach, glm::vec2 by) {
  const float len = std::max(s.length() - s.radius(), 0.0f), half = s.tip_width() / 2 - s.radius();
  const Frame f{s.pivot() + by, s.axis(), s.normal()};
  // The box in local coordinates, then the two tapered sides pushed out by reach.
  Convex p;
  p.n = 4;
  p.v = {glm::vec2{-reach, -(half + reach)}, {len + reach, -(half + reach)}, {len + reach, half + reach},
         {-reach, half + reach}};
  const float side = std::sqrt(len * len + half * half);
  p.finish();
  p = clip(p, {-half, len}, reach * side);
  p = clip(p, {-half, -len}, reach * side);
  for (int i = 0; i < p.n; ++i) p.v[i] = f(p.v[i].x, p.v[i].y);
  p.finish();
  return p;
}

Convex inner_polygon(const BladeShape& s, float depth) {
  const float rho = s.radius() - depth;
  Convex p;
  if (rho <= 0) return p;
  const float len = std::max(s.length() - s.radius(), 0.0f), half = s.tip_width() / 2 - s.radius();
  const float side = std::max(std::sqrt(len * len + half * half), 1e-6f);
  const glm::vec2 na{-half / side, len / side}, nb{-half / side, -len / side};
  const glm::vec2 p0{0, 0}, p1{len, half}, p2{len, -half};
  // Four points on the boundary of the triangle dilated by rho: their hull
  // lies inside that shape, which lies `depth` inside the outline. Four, not
  // the seven that would also follow the rounded ends: every cut by this
  // polygon splits a piece into up to one per edge, and on llvmpipe each
  // triangle costs about a microsecond, more than the slivers it would save.
  const glm::vec2 pts[4] = {p0 + nb * rho, p2 + nb * rho, p1 + na * rho, p0 + na * rho};
  const Frame f{s.pivot(), s.axis(), s.normal()};
  p.n = 4;
  for (int i = 0; i < 4; ++i) p.v[i] = f(pts[i].x, pts[i].y);
  p.finish();
  return p;
}

void subtract(std::vector<Convex>& pieces, const Convex& q, std::vector<Convex>& scratch, std::size_t limit,
              const ShadeCost* cost) {
  if (q.empty()) return;
  // q as half-planes dot(a, x) <= c (counter-clockwise or not: the sign is
  // taken from its centre), found once for all the pieces.
  glm::vec2 centre{0, 0};
  for (int i = 0; i < q.n; ++i) centre += q.v[i];
  centre /= static_cast<float>(q.n);
  std::array<glm::vec2, Convex::kMax> normal;
  std::array<float, Convex::kMax> offset;
  for (int i = 0; i < q.n; ++i) {
    const glm::vec2 s = q.v[i], e = q.v[(i + 1) % q.n];
    glm::vec2 a{e.y - s.y, s.x - e.x};
    float c = a.x * s.x + a.y * s.y;
    if (a.x * centre.x + a.y * centre.y > c) a = -a, c = -c;
    normal[i] = a, offset[i] = c;
  }
  // Some edge of q has all of p on its outer side: they do not overlap (most
  // boxes that overlap hold polygons that do not: blades lie slanted).
  auto apart = [&](const Convex& p) {
    for (int i = 0; i < q.n; ++i) {
      int out = 0;
      while (out < p.n && normal[i].x * p.v[out].x + normal[i].y * p.v[out].y >= offset[i]) ++out;
      if (out == p.n) return true;
    }
    return false;
  };
  scratch.clear();
  for (const Convex& p : pieces) {
    if (disjoint(p, q) || scratch.size() + q.n > limit || apart(p)) {
      scratch.push_back(p);
      continue;
    }
    Convex rest = p;
    const std::size_t first = scratch.size();
    float left = 0;  // what the pieces outside q cost
    for (int i = 0; i < q.n && !rest.empty(); ++i) {
      const Convex outside = clip(rest, -normal[i], -offset[i]);
      if (!outside.empty()) {
        scratch.push_back(outside);
        if (cost) left += cost->of(outside);
      }
      rest = clip(rest, normal[i], offset[i]);
    }
    if (cost && left >= cost->of(p)) {  // not worth it: drawn whole, q paints over it
      scratch.resize(first);
      scratch.push_back(p);
    }
  }
  pieces.swap(scratch);
}

}  // namespace fandeck
