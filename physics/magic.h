// Magic primitives on top of World's constraints: a finger's grip (super
// strength grab and release with velocity), body telekinesis (fly a whole
// body to a pose by a deadline) and the lucky shot (decide at release, from
// the predicted trajectory, whether a toss docks; then draw it in).
#pragma once

#include <glm/vec2.hpp>

#include "physics/world.h"

namespace fandeck {

// --- grip: one reusable Grab slot per finger -------------------------------
// The paper's super strength, rate-invariant: an XPBD spring so stiff
// (250 Hz, critically damped; rigid where a step cannot show that) that the
// gripped point trails a finger at 500 px/s by under a pixel at any step rate
// and iteration count, solved where the slot sits (create it after the
// body's own constraints, so it has the last word while they still act).
inline Stiffness grip_strength() { return Stiffness::spring(250, 1); }

ConstraintId add_grip(World& w, Stiffness s = grip_strength(), int condition = -1);
// Grip segment a->b (a pivot and a tip; a == b for a single particle) at the
// touch point (projected onto the segment, the normal offset kept), and
// start following `finger`. `hinged`: a is held by a hinge, so only b moves
// (the blade swings about it; GrabHold::swing, which its owner may make a
// tug). False (and nothing gripped) on bad input.
bool grip(World& w, ConstraintId slot, int a, int b, glm::vec2 touch, glm::vec2 finger,
          bool hinged = false);
void move_grip(World& w, ConstraintId slot, glm::vec2 finger);
// Let go; the gripped point leaves with `velocity` (px/s), set through the
// previous positions of the gripped particles (mass-weighted).
void release_grip(World& w, ConstraintId slot, glm::vec2 velocity);
// Where the gripped point is now (px).
glm::vec2 gripped_point(const World& w, ConstraintId slot);

// --- telekinesis for a whole body -------------------------------------------
// `momentum` false: Telekinesis (an eased path from rest, whatever the body
// was doing); true: Homing (the flight starts with the body's own velocity
// and bends into the goal: a thrown body keeps its throw).
struct Flight {
  int body = -1;
  ConstraintId first;  // one Telekinesis (or Homing) per particle, consecutive
};
Flight add_flight(World& w, int body, bool momentum = false);
void fly_body(World& w, const Flight& f, Pose goal, double duration_s);
void land(World& w, const Flight& f);  // stop holding the body
bool flying(const World& w, const Flight& f);
bool arrived(const World& w, const Flight& f);  // enabled and past its deadline

// --- lucky shot ----------------------------------------------------------------
struct AimCone {
  float half_angle = 0.35f;  // rad: aim error still captured (20 degrees)
  float min_speed = 250;     // px/s: slower releases are not throws
  float reach = 0.3f;        // the natural glide must cover this share of the way
  friend bool operator==(const AimCone&, const AimCone&) = default;
};

struct ShotVerdict {
  bool capture = false;
  float aim_error = 0;       // rad between the throw and the dock direction
  float glide_px = 0;        // how far the body would glide on its own
  glm::vec2 rest_point{0, 0};  // where it would stop without magic
  double arrive_s = 0;       // suggested time to draw it in
};

// From the release position and velocity and the world's damping, predict the
// glide (exponential decay: |v| / damping; no damping = unbounded) and decide.
ShotVerdict judge_shot(glm::vec2 from, glm::vec2 velocity, glm::vec2 dock, float damping_per_s,
                       const AimCone& cone = {});

}  // namespace fandeck
