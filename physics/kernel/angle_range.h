// AngleRange: the angle of segment p->q, measured from segment r0->r1 (or
// from the +x axis when r0 < 0), stays within [lo, hi] (wrapped, radians,
// clockwise on screen positive). lo == hi is an angle spring: a rotation goal
// about the pivot p. With scalar >= 0 the range is [lo + lo_per_scalar s,
// hi + hi_per_scalar s] (e.g. the fan's open state): read only, or, with
// push_scalar, coupled both ways (moving the angle moves the scalar, by its
// inverse mass).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/angle.h"
#include "physics/constraint.h"

namespace fandeck {

// How much of an ordering push a held segment's tip takes (super strength).
constexpr float kHeldShare = 0.02f;
// The most an ordering corrects in one projection (radians, 4 degrees), as
// Box2D caps a contact's push-out speed and PhysX a depenetration velocity:
// one crossed further (switched on far from satisfied, as a closed fan's
// spacing meeting blades a visitor left apart, or pushed through by a
// crowd's grips) closes in over a few sweeps instead of turning the whole
// correction into velocity at once, which threw the fan about at the
// engine's speed cap. bench-soak, seeds 1-40: visits left moving a minute
// later 182 -> 67 (3 degrees: 74, but a strong re-orient then overshot 0.52
// degrees; 4: 0.34; uncapped: 0.21). Capped only on the substep a record
// came on, it did nothing (194).
constexpr float kShockStep = 0.07f;

struct AngleRange {
  static constexpr const char* kName = "AngleRange";
  std::int32_t p = 0, q = 0, r0 = -1, r1 = -1;
  float lo = 0, hi = 0;
  std::int32_t scalar = -1;
  float lo_per_scalar = 0, hi_per_scalar = 0;
  bool push_scalar = false;
  // Shock propagation (Guendelman et al. 2003): the segment met first in the
  // current sweep direction is treated as immovable, so a push travels down a
  // whole chain of ordered blades in one sweep instead of fading by half per
  // link; alternate sweeps (odd iterations) carry pushes the other way.
  // Sides of very different mass (over 4x) are weighted by mass as usual.
  // A shock record corrects at most kShockStep a projection.
  bool shock = false;
  // p and r0 sit on hinges: turn the segments about them (move q and r1 only),
  // rather than waste half of each correction on a pivot the hinge pulls back.
  bool hinged = false;
  // A finger holds segment p->q (held_q) or r0->r1 (held_r): super strength.
  // To the ordering the held one weighs 50x its mass, so a push goes to its
  // neighbour, not back into the finger. (Only here: to its own rod and
  // hinge it keeps its mass; a heavy tip there levers the pivot off the
  // rivet, and the hinge's pull back fed the grip's next correction.)
  bool held_q = false, held_r = false;
  // Derived from lo / hi by prepare() (the World calls it after every add or
  // edit): mid-range direction and half-width, so the solver tests
  // containment with products only, and the bounds' directions to measure a
  // violation from the nearer bound.
  float cos_mid = 1, sin_mid = 0, sin2_half = 0;
  float cos_lo = 1, sin_lo = 0, cos_hi = 1, sin_hi = 0;
  bool wide = false;  // half-width > 90 degrees (test the complement cone)
  bool point = false;  // lo == hi: an angle spring, never inside
  float at_scalar = 0;  // the scalar value the derived fields are for (NaN: none yet)
  ConstraintHead head{};  // last, so designated initialisers can skip it
};

inline const char* check(const AngleRange& c, const Extent& e) {
  if (!e.particle(c.p) || !e.particle(c.q)) return "particle out of range";
  if (!((c.r0 < 0 && c.r1 < 0) || (e.particle(c.r0) && e.particle(c.r1)))) return "reference out of range";
  if (c.scalar >= 0 && !e.scalar(c.scalar)) return "scalar out of range";
  if (!finite(c.lo) || !finite(c.hi) || !finite(c.lo_per_scalar) || !finite(c.hi_per_scalar))
    return "range not finite";
  return nullptr;
}

// The directions of the range [lo, hi] for the products-only test.
inline void derive(AngleRange& c, float lo, float hi) {
  const float mid = 0.5f * (lo + hi);
  const float half = std::min(0.5f * (hi - lo), kPi);
  c.cos_mid = std::cos(mid);
  c.sin_mid = std::sin(mid);
  c.wide = half > 0.5f * kPi;
  c.point = lo == hi;
  const float sh = std::sin(c.wide ? kPi - half : half);
  c.sin2_half = sh * sh;
  c.cos_lo = std::cos(lo);
  c.sin_lo = std::sin(lo);
  c.cos_hi = std::cos(hi);
  c.sin_hi = std::sin(hi);
}

inline void prepare(AngleRange& c) {
  if (c.scalar < 0) {
    if (c.hi < c.lo) std::swap(c.lo, c.hi);
    derive(c, c.lo, c.hi);
  } else {
    c.at_scalar = std::numeric_limits<float>::quiet_NaN();  // derived when first solved
  }
}

// A range scaled by a scalar is re-derived only when the scalar has moved
// (rarely while a finger leafs: the open state rests).
inline void follow_scalar(AngleRange& c, float sv) {
  if (sv == c.at_scalar) return;
  const float lo = c.lo + c.lo_per_scalar * sv;
  const float hi = std::max(lo, c.hi + c.hi_per_scalar * sv);
  derive(c, lo, hi);
  c.at_scalar = sv;
}

template <class V>
void links(const AngleRange& c, const Extent&, V&& v) {
  v.particle(c.p), v.particle(c.q);
  if (c.r0 >= 0) v.particle(c.r0), v.particle(c.r1);
  if (c.scalar >= 0) v.scalar(c.scalar);
}

// What its projection may change: the scalar only when it pushes it (many
// ranges read one open state; they need not be solved one after another).
template <class V>
void writes(const AngleRange& c, const Extent&, V&& v) {
  v.particle(c.p), v.particle(c.q);
  if (c.r0 >= 0) v.particle(c.r0), v.particle(c.r1);
  if (c.scalar >= 0 && c.push_scalar) v.scalar(c.scalar);
}

// The violation, by products only (no trigonometry); false inside.
inline bool angle_error(const AngleRange& c, glm::vec2 u, glm::vec2 rv, float uu, float rr, float& C, bool& above) {
  const glm::vec2 rm{c.cos_mid * rv.x - c.sin_mid * rv.y, c.sin_mid * rv.x + c.cos_mid * rv.y};
  const float cs = rm.x * u.x + rm.y * u.y, sn = rm.x * u.y - rm.y * u.x;
  const float nn = uu * rr;
  if (c.point) {  // the bound is the mid direction: measure from it at once
    above = sn > 0;
    const float inv = 1 / std::sqrt(nn);
    C = pseudo_angle(sn * inv, cs * inv);
    return true;
  }
  const bool inside = c.wide ? !(cs < 0 && sn * sn < c.sin2_half * nn) : (cs >= 0 && sn * sn <= c.sin2_half * nn);
  if (inside) return false;
  // Outside: measure from the nearer bound, where the pseudo-angle is
  // accurate (it is the sine of a small angle).
  above = sn > 0;
  const float cb = above ? c.cos_hi : c.cos_lo, sb = above ? c.sin_hi : c.sin_lo;
  const glm::vec2 rb{cb * rv.x - sb * rv.y, sb * rv.x + cb * rv.y};
  const float inv = 1 / std::sqrt(nn);  // nn > 0: both segments have length
  C = pseudo_angle((rb.x * u.y - rb.y * u.x) * inv, (rb.x * u.x + rb.y * u.y) * inv);
  return above ? C >= 0 : C <= 0;  // else rounding at the boundary
}

inline void project(AngleRange& c, const Solve& s) {
  glm::vec2* x = s.x;
  const glm::vec2* xp = s.xp;
  const float* w = s.w;
  const glm::vec2 u = x[c.q] - x[c.p];
  const glm::vec2 rv = c.r0 < 0 ? glm::vec2{1, 0} : x[c.r1] - x[c.r0];
  const float uu = u.x * u.x + u.y * u.y, rr = rv.x * rv.x + rv.y * rv.y;
  if (!(uu > 1e-12f) || !(rr > 1e-12f)) return;
  if (c.scalar >= 0) follow_scalar(c, s.s[c.scalar]);
  float C = 0;
  bool above = false;
  if (!angle_error(c, u, rv, uu, rr, C, above)) return;
  const float gs = c.scalar < 0 ? 0 : (above ? -c.hi_per_scalar : -c.lo_per_scalar);  // d C / d scalar
  if (C * C * uu <= s.slop * s.slop) return;  // within slop at the tip
  const float iu = 1 / uu, ir = c.r0 < 0 ? 0.0f : 1 / rr;
  const glm::vec2 gu = perp(u) * iu;
  const glm::vec2 gr = perp(rv) * ir;
  float wp = c.hinged ? 0 : w[c.p], wq = w[c.q];
  float wr0 = c.r0 < 0 || c.hinged ? 0 : w[c.r0], wr1 = c.r0 < 0 ? 0 : w[c.r1];
  if (c.held_q) wq *= kHeldShare;
  if (c.held_r) wr1 *= kHeldShare;
  const float ws = c.scalar < 0 || !c.push_scalar ? 0 : s.sw[c.scalar];
  const float Wu = (wp + wq) * iu, Wr = (wr0 + wr1) * ir;
  float W = Wu + Wr + ws * gs * gs;
  // The side met first in this sweep holds, unless the other is far heavier
  // (a gripped blade): then mass decides.
  if (c.shock && Wu > 0 && Wr > 0 && Wu < 4 * Wr && Wr < 4 * Wu) {
    if (s.odd) wp = wq = 0, W -= Wu;
    else wr0 = wr1 = 0, W -= Wr;
  }
  if (!(W > 0)) return;
  const StiffnessCoeffs& k = s.k[c.head.stiffness];
  float dC = 0;
  if (k.gamma != 0) {
    const glm::vec2 du = (x[c.q] - xp[c.q]) - (x[c.p] - xp[c.p]);
    dC = gu.x * du.x + gu.y * du.y;
    if (c.r0 >= 0) {
      const glm::vec2 dr = (x[c.r1] - xp[c.r1]) - (x[c.r0] - xp[c.r0]);
      dC -= gr.x * dr.x + gr.y * dr.y;
    }
    if (c.scalar >= 0) dC += gs * (s.s[c.scalar] - s.sp[c.scalar]);
  }
  if (c.shock) C = std::clamp(C, -kShockStep, kShockStep);
  float dl = row(k, C, W, c.head.lambda, dC);
  if (ws > 0) {
    float& sv = s.s[c.scalar];
    const float want = sv + ws * gs * dl;
    const float got = std::clamp(want, s.s_lo[c.scalar], s.s_hi[c.scalar]);
    if (got != want) {  // the scalar is at its bound: the rest moves the particles
      const float Wp = W - ws * gs * gs;
      const float rest = C + gs * (got - sv);
      sv = got;
      if (!(Wp > 0)) return;
      float fresh = 0;
      dl = row(k, rest, Wp, fresh, dC);
    } else {
      sv = want;
    }
  }
  // Weightless ends (a hinge, the held side of a shock) are not written.
  if (wq != 0) x[c.q] += (wq * dl) * gu;
  if (wp != 0) x[c.p] -= (wp * dl) * gu;
  if (c.r0 >= 0) {
    if (wr1 != 0) x[c.r1] -= (wr1 * dl) * gr;
    if (wr0 != 0) x[c.r0] += (wr0 * dl) * gr;
  }
}

}  // namespace fandeck
