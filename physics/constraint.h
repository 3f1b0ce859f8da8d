// What every constraint kind shares. A kind is one header under
// physics/kernel/: a plain record (ending in a ConstraintHead), `check` (is the
// record valid for this world), `links` (the particles and scalars it acts
// on: for sleeping) and `project` (one Gauss-Seidel projection). The World
// keeps each kind's records in one contiguous array and solves them in
// creation order; physics/kinds.h lists the kinds. No heap object, no
// virtual call per constraint.
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

#include "physics/maths.h"
#include "physics/stiffness.h"

namespace fandeck {

class World;

// A record's kind: its position in physics/kinds.h's list.
using ConstraintKind = std::uint8_t;

struct ConstraintId {
  ConstraintKind kind = 0;
  std::int32_t index = -1;
  bool valid() const { return index >= 0; }
  friend bool operator==(const ConstraintId&, const ConstraintId&) = default;
};

// Shared by every record: the paper's Relax[strength, condition].
struct ConstraintHead {
  std::uint16_t stiffness = 0;   // index into World's stiffness table
  std::int16_t condition = -1;   // World condition index; -1 = always
  bool enabled = true;
  std::int16_t light = -1;       // while this condition holds, solved in fewer sweeps (World::lighten)
  float lambda = 0;              // XPBD multiplier (x row), reset each substep
  float lambda_y = 0;            // second row for 2-D goals
};

// A body: particles [first, first + count) and their rest shape.
struct Body {
  std::int32_t first = 0, count = 0;
};

// What `check` and `links` may know of the world.
struct Extent {
  int particles = 0, scalars = 0, bodies = 0;
  const Body* body = nullptr;
  bool particle(int i) const { return i >= 0 && i < particles; }
  bool scalar(int s) const { return s >= 0 && s < scalars; }
  bool has_body(int b) const { return b >= 0 && b < bodies; }
};

// What a kernel reads and writes during a substep's solve. Contract: a
// projection changes no node whose inverse mass here (w, sw) is 0, so a
// record whose free nodes all sleep can be solved as a no-op.
struct Solve {
  glm::vec2* x;          // positions (written)
  glm::vec2* xp;         // previous positions (velocity = x - xp)
  const float* w;        // inverse masses
  float* s;              // scalars
  float* sp;             // previous scalars
  const float* sw;       // scalar inverse masses
  const float* s_lo;     // scalar hard bounds
  const float* s_hi;
  const Body* bodies;
  const glm::vec2* rest;  // particles' rest positions in their body's frame
  const StiffnessCoeffs* k;
  std::uint16_t* calm;   // substeps at rest per particle: a kernel driving
                         // motion by time zeroes it (keep_awake)
  float slop;            // px: smaller errors are left alone
  bool odd;              // odd iteration (sweeps backward when symmetric)
  std::int64_t substep;  // substeps done before this one (clock of timed magic)
  World* world;          // for custom constraints only
  const float* sw_own;   // scalars' own inverse masses: 0 when pinned (sw is
                         // also 0 while one sleeps)

  void keep_awake(int particle) const { calm[particle] = 0; }
};

// One XPBD row: error C, effective inverse mass W, dC = grad C . (x - x_prev).
// Returns the multiplier change; the caller moves particle i by w_i grad_i dl.
inline float row(const StiffnessCoeffs& k, float C, float W, float& lambda, float dC) {
  if (k.lerp) return -k.k * C / W;
  const float dl = (-C - k.a * W * lambda - k.gamma * dC) / (W * (1 + k.gamma + k.a));
  lambda += dl;
  return dl;
}

// Packed lanes: one division or square root instruction for several
// independent quotients. Each lane is rounded exactly as its scalar operation
// (IEEE 754), so the bits are those of the scalar code, at a fraction of the
// divider's time, which bounds the kernels (GCC and Clang vector extensions:
// SSE on x86, NEON on ARM).
typedef float Lanes4 __attribute__((vector_size(16)));

// Two XPBD rows sharing W and stiffness (a 2-D goal), as row() twice.
inline glm::vec2 row2(const StiffnessCoeffs& k, glm::vec2 C, float W, float& lx, float& ly, glm::vec2 dC) {
  if (k.lerp) return {-k.k * C.x / W, -k.k * C.y / W};
  const float den = W * (1 + k.gamma + k.a);
  const Lanes4 num{-C.x - k.a * W * lx - k.gamma * dC.x, -C.y - k.a * W * ly - k.gamma * dC.y, 1, 1};
  const Lanes4 dl = num / Lanes4{den, den, 1, 1};
  lx += dl[0];
  ly += dl[1];
  return {dl[0], dl[1]};
}

}  // namespace fandeck
