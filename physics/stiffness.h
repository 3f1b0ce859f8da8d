// Stiffness: how hard a constraint pulls toward its goal, expressed so that
// one setting gives the same motion at any step rate and iteration count.
//
// A spring setting is an XPBD compliance relative to the constraint's own
// effective mass (so "settles in 150 ms" means that for a light blade and a
// heavy cover alike). Its discrete coefficients are matched to the exact
// continuous response of a damped oscillator at the substep h, so the motion
// does not drift with h; XPBD's multiplier makes extra iterations converge
// instead of stiffening. `lerp` is the paper's per-iteration strength, kept
// for comparison: its motion changes with the rate and the iteration count.
#pragma once

#include <cstdint>

namespace fandeck {

struct Stiffness {
  enum class Mode : std::uint8_t { rigid, spring, lerp };
  Mode mode = Mode::rigid;
  float hz = 0;    // spring: natural frequency of the constraint alone (Hz); 0 = no pull
  float zeta = 1;  // spring: damping ratio (1 critical, < 1 bouncy, > 1 sluggish)
  float k = 1;     // lerp: fraction of the error removed per iteration, [0, 1]

  // Absolute magic: the goal is met exactly each iteration (strength 1).
  static Stiffness rigid() { return {}; }
  static Stiffness spring(float hz, float zeta = 1.0f);
  // Critically damped: covers `fraction` of the way to the goal in `seconds`.
  static Stiffness settle(float seconds, float fraction = 0.9f);
  // The paper's raw per-iteration lerp (NOT rate-invariant).
  static Stiffness lerp(float k);

  friend bool operator==(const Stiffness&, const Stiffness&) = default;
};

// What the solver uses at substep h. For XPBD rows: the compliance relative to
// the effective mass, a = alpha~ / W, and the damping gamma; both 0 = rigid.
struct StiffnessCoeffs {
  bool lerp = false;
  float a = 0;
  float gamma = 0;
  float k = 1;       // lerp fraction, or a rate-invariant per-iteration share for custom constraints
};

StiffnessCoeffs coefficients(const Stiffness& s, double h, int iterations);

}  // namespace fandeck
