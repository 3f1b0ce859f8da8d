#include "physics/stiffness.h"

#include <algorithm>
#include <cmath>

#include "physics/maths.h"

namespace fandeck {


Stiffness Stiffness::spring(float hz, float zeta) {
  Stiffness s;
  s.mode = Mode::spring;
  s.hz = finite(hz) ? std::max(hz, 0.0f) : 0.0f;
  s.zeta = finite(zeta) ? std::clamp(zeta, 0.0f, 100.0f) : 1.0f;
  return s;
}

Stiffness Stiffness::settle(float seconds, float fraction) {
  if (!finite(seconds) || seconds <= 0) return rigid();
  if (!finite(fraction)) fraction = 0.9f;
  fraction = std::clamp(fraction, 1e-4f, 0.9999f);
  // Critically damped step response: remaining error (1 + x) e^-x, x = omega t.
  // Solve (1 + x) e^-x = 1 - fraction by bisection (monotone in x).
  const double target = 1.0 - fraction;
  double lo = 0, hi = 60;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.5 * (lo + hi);
    ((1 + x) * std::exp(-x) > target ? lo : hi) = x;
  }
  const double omega = 0.5 * (lo + hi) / seconds;
  return spring(static_cast<float>(omega / (2 * kPi)), 1.0f);
}

Stiffness Stiffness::lerp(float k) {
  Stiffness s;
  s.mode = Mode::lerp;
  s.k = finite(k) ? std::clamp(k, 0.0f, 1.0f) : 0.0f;
  return s;
}

StiffnessCoeffs coefficients(const Stiffness& s, double h, int iterations) {
  StiffnessCoeffs c;
  iterations = std::max(iterations, 1);
  if (s.mode == Stiffness::Mode::rigid) return c;
  if (s.mode == Stiffness::Mode::lerp) {
    c.lerp = true;
    c.k = s.k;
    return c;
  }
  const double omega = 2 * kPi * s.hz;
  const double wh = omega * h;
  if (wh <= 0) {  // no pull at all
    c.lerp = true;
    c.k = 0;
    return c;
  }
  // Custom constraints get a per-iteration share with the same first-order rate.
  c.k = static_cast<float>(1 - std::exp(-wh / iterations));
  if (wh > 20) return c;  // far stiffer than one substep can show: rigid
  // Poles of the continuous oscillator mapped exactly to z = e^(s h); then pick
  // the implicit-Euler (XPBD) spring and damper with those same poles:
  //   (omega' h)^2 = (1 - S + P) / P,  2 zeta' omega' h = (S - 2P) / P.
  const double z = s.zeta;
  double P, S;
  P = std::exp(-2 * z * wh);
  if (z < 1) {
    S = 2 * std::exp(-z * wh) * std::cos(wh * std::sqrt(1 - z * z));
  } else {
    const double r = wh * std::sqrt(z * z - 1);
    S = std::exp(-z * wh + r) + std::exp(-z * wh - r);
  }
  const double num = 1 - S + P;  // > 0 for any positive omega h
  if (!(num > 1e-300)) return c;
  c.a = static_cast<float>(P / num);
  c.gamma = static_cast<float>(std::max(0.0, (S - 2 * P) / num));
  return c;
}

}  // namespace fandeck
