// Fan: the colour fan deck of "The Magic of UI Physics", built only from the
// engine's constraints, with the intent API the daemon's gesture binding calls.
//
// Coordinates are screen pixels (x right, y down; angles clockwise on screen).
// Every intent carries the event's own timestamp in MICROSECONDS (TouchFrame's
// t_us); the fan first advances its fixed-step world to that time, then acts.
// Time never comes from a clock, so replaying the same events at any speed,
// chunked any way, gives bit-identical state. Velocities are px/s.
//
// Model (the paper's listing, declared in one table in fan.cpp): the heavy
// cover hinges at the ring; N category blades hinge on the ring through a
// hinge that breaks by distance (detach), each with M sub-blades hinged on
// it. Every behaviour is a constraint with a kind, a strength (a named
// slider below) and a condition (magic, open state, lock, grid, attached);
// intents change goals and conditions.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "physics/catalogue.h"
#include "physics/fan_snapshot.h"
#include "physics/magic.h"
#include "physics/world.h"

namespace fandeck {

struct FanParams {
  glm::vec2 ring{640, 640};      // px: the rivet all category blades hinge on
  float cover_deg = -170;        // cover direction at start (pointing left)
  float blade_length = 300, blade_width = 60;  // px (width at the tip)
  float sub_length = 170, sub_width = 40;      // px
  // Where sub-blades hinge along their blade (0 ring, 1 tip), at most where a
  // folded sub-blade's tip meets its blade's tip (nothing sticks out).
  float sub_hinge = 1;
  float cover_inverse_mass = 0.3f;   // the cover is 3x a blade: it yields to a pushed stack...
  float ring_inverse_mass = 0.005f;  // ...its rivet is 200x: a drag across the cover
                                     // turns it about the ring, a pull along it moves the fan
  float blade_inverse_mass = 1, sub_inverse_mass = 2;
  // Open: slots every open_deg, neighbours never closer than min_deg;
  // while opening or closing no further apart than max_deg; closed: stacked
  // within closed_deg. Open and at rest, a blade stays where it is put.
  float open_deg = 12, min_deg = 6, max_deg = 20, closed_deg = 0.5f;
  float sub_open_deg = 15, sub_min_deg = 6, sub_max_deg = 18;  // the same for sub-blades, but bloomed
  float sub_first_deg = 30;  // the first stands this far off its blade: clear of it, so it shows
  float spread_hz = 3, spread_zeta = 0.6f;  // spacing and grouping springs: the jiggle that settles
  // Open/close and bloom drift: the open state (a bloom) reaches its end in
  // drift_s and stops there, at its bound (the paper's OpenState += .01 until
  // it is 0 or 1): a spring that only nears its goal crept on for a second.
  float drift_s = 0.7f, drift_zeta = 0.8f;
  float damping_per_s = 4;       // air: a flicked blade glides |v| / damping px
  // The paper's design-time sliders, strength in [0, 1] (1 = rigid); exposed
  // in the TOML config. Lower is softer and bouncier.
  float lock_strength = 0.85f;
  float reorient_strength = 0.5f;
  float grid_strength = 0.7f;
  // Detach: with a finger on the cover, a blade pulled off its rivet tears
  // once its hinge (a stiff spring, hinge_hz) stretches detach_px; the fan
  // feels only the hinge's pull (a small jerk), then springs back to where
  // it was. Re-attach: bring the blade's hinge within attach_px of the ring
  // (it slots in within dock_s), or toss it.
  float hinge_hz = 30, detach_px = 18, attach_px = 60, dock_s = 0.25f;
  // Lucky shot: a toss within 35 degrees either side of the line from the
  // blade's hinge to the ring docks, with 5 degrees more for the aim a
  // finger's last frames give (the cone stood at 34.95: a toss at 35 missed).
  AimCone aim{0.698f, 250, 0.3f};  // 40 degrees, 250 px/s, a glide of 0.3 of the way
  float edge_hz = 8;             // the screen's edge pushes loose blades back in
  float grid_s = 0.6f, grid_gap = 16;  // grid flights: most of the way in grid_s; px between cells
  bool magic = true;             // false = scene 0: natural constraints only
  // 120 Hz, 8 iterations (a folded family gets the last 4 while the fan opens
  // or closes: Fan::lighten_family); rest below 2 px/s (a creep nobody sees)
  // so an idle fan sleeps.
  WorldConfig world{.iterations = 8, .light_iterations = 4, .sleep_speed = 2};
  friend bool operator==(const FanParams&, const FanParams&) = default;
};

struct Part {
  enum class Kind : std::uint8_t { none, cover, blade, sub_blade };
  Kind kind = Kind::none;
  int blade = -1;  // category index for blade and sub_blade
  int sub = -1;    // sub-blade index
  friend bool operator==(const Part&, const Part&) = default;
};

class Fan {
 public:
  explicit Fan(Catalogue catalogue = demo_catalogue(), FanParams params = {});
  // A reloaded fan (fan_adopt.cpp): `from`'s state carried over by label; see Carry.
  Fan(const Fan& from, Catalogue catalogue, FanParams params);
  Fan(const Fan&) = delete;  // its conditions point back at it
  Fan& operator=(const Fan&) = delete;

  Part hit_test(glm::vec2 p) const;  // the topmost part drawn there
  // A finger lands on a part (usually hit_test's answer) and grips it there.
  bool finger_begin(int finger, Part part, glm::vec2 p, std::int64_t t_us);
  void finger_move(int finger, glm::vec2 p, std::int64_t t_us);
  void finger_end(int finger, glm::vec2 p, glm::vec2 velocity_px_s, std::int64_t t_us);
  void tap(Part part, std::int64_t t_us);     // cover: open/close; blade: bloom/fold
  bool set_lock(bool on, std::int64_t t_us);  // false in scene 0
  bool reorient(int blade, std::int64_t t_us);  // -1 stops; false if not possible
  bool set_grid(bool on, std::int64_t t_us);
  // Scene 0 (false) or the paper's magic (true), at run time; true once done.
  bool set_magic(bool on, std::int64_t t_us);
  void resize(float width, float height, std::int64_t t_us);
  void advance_to(std::int64_t t_us);         // run the fixed steps up to t_us
  void release_all(std::int64_t t_us);        // every finger lets go, at rest (its touch is forgotten)

  FanSnapshot snapshot() const;
  bool at_rest() const;  // nothing moving, no finger down, nothing in flight

  float open() const { return world_.scalar(open_); }
  // Locked: by set_lock, or by two fingers on the cover.
  bool locked() const { return magic_ && (locked_ || cover_fingers() >= 2); }
  bool grid() const { return grid_; }
  bool magic() const { return magic_; }
  bool attached(int blade) const { return seated(blade); }  // on the ring (a docking blade once it lands)
  bool expanded(int blade) const { return world_.get<ScalarGoal>(blades_[blade].bloom_goal).goal > 0.5f; }
  int blade_count() const { return static_cast<int>(blades_.size()); }
  const FanParams& params() const { return params_; }
  const World& world() const { return world_; }
  // Pivot and tip particles of the cover (blade -1), a blade, or a sub-blade.
  std::array<int, 2> particles(Part part) const;
  float angle(Part part) const;  // radians
  std::vector<int> draw_order() const;  // bottom to top: blade indices, -1 the cover

 private:
  // The conditions of the constraint table (fan.cpp), per blade where it matters.
  // A family's records are solved only while it is not carried:
  // rule(r, i, true) is rule r and not carried(i).
  enum class Rule : std::uint8_t {
    ordered, spacing, grouped, pinned, locked, turning, loose, grid, blooming, family, anchored,
    sub_min_gap, sub_max_gap, sub_gaps, sub_hinged, carried, trailing
  };
  struct Blade {
    int body = -1, pivot = -1, tip = -1, bloom = -1;  // bloom: scalar
    ConstraintId hinge, gap_min, gap_max, span, spread, group, lock, turn, hold[2], level, edge[2], bloom_goal;
    Flight flight;
    std::vector<Flight> sub_flight;  // folded along, so they bring no swing of their own
    bool was_seated = true, docking = false, strayed = false;  // strayed: taken away since torn off
    bool tangled = false;  // its family let go out of order: the orderings wait till the slots have it home
    float grid_rel = 0;  // angle from the cover before the grid (undo)
    mutable bool carried = false;  // carried_now's: carried() at condition reading carried_reading
    mutable std::uint64_t carried_reading = ~0ull;
    int bloomed_at = 0;  // the count of blooms when it last bloomed: the latest is drawn on top
    std::vector<int> sub_body;
    std::vector<ConstraintId> sub_order;  // each sub-blade's ordering: min gap, max gap, both; in order
    std::vector<ConstraintId> sub_rod, sub_pin;  // each sub-blade's rod and hinge on its blade
    std::vector<ConstraintId> sub_hold;   // the grid's pull on each sub-blade's particles, pairs in order
    std::vector<ConstraintId> sub_slot;   // each sub-blade's place on the blade, times the bloom
    std::vector<int> sub_rider;           // each sub-blade's two particles, riders on the blade
  };
  struct Finger { int id = -1; Part part; ConstraintId grip; };  // id -1: free slot
  struct Carry;  // fan_adopt.cpp: a reload's state transfer, departures and relayout
  friend struct Carry;
  struct Leaving { std::vector<int> bodies; std::vector<Flight> flights; BladeSnapshot look; };

  void declare();  // the table
  void declare_blade(int i);
  void declare_subs(int i);
  void declare_grid(int i, Stiffness grid);
  bool holds(Rule r, int blade) const;
  int rule(Rule r, int blade = -1, bool of_family = false);
  void lighten_family(int i);
  int add_blade_body(glm::vec2 pivot, float angle, float length, float inverse_mass, ConstraintId* rod = nullptr);
  float sub_hinge() const;
  std::array<float, 2> folded_at() const;  // a folded sub-blade's ends, as shares of its blade from the ring
  bool trailing(int i) const;
  bool in_order(int i) const;  // its family's orderings hold: not tangled, or a finger leafs it
  bool carried_now(int i) const;
  bool seated(int b) const { return world_.get<Hinge>(blades_[b].hinge).head.enabled; }
  bool spacing() const;
  void relink();
  void weigh_held();
  void arm_breaks();
  void seat(int b, bool on);
  void torn(int b);
  void dock(int b, float seconds, float angle);
  bool came_back(int b);  // loose, it has been away and its hinge is near the ring again
  void land_all(int b);
  void let_go(Finger& f, glm::vec2 velocity);
  void after_cover_release();
  void anchor_here();
  void on_step();
  void capture_lock();
  void capture_group(bool even);
  void capture_family(int blade, bool even);
  void untangle(int blade);  // after a step: a tangled family home at its slots is in order again
  void aim(ConstraintId id, float angle);
  void place_cells();
  void capture_grid_rel(float cover);
  void apply_magic();
  float slot_angle(int b) const;
  Pose cell(int b) const;
  Finger* finger(int id);
  int cover_fingers() const;
  bool held(Part part) const;  // a finger on that part itself
  bool held_family(int blade) const;  // a finger on one of its sub-blades
  bool carried(int blade) const;      // its folded family rides it, not solved
  bool stacked(int blade) const;      // it and its family asleep, the family folded on it

  Catalogue cat_;
  FanParams params_;
  World world_;
  int cover_body_ = -1, ring_ = -1, cover_tip_ = -1, open_ = -1;
  ConstraintId open_goal_, cover_turn_, anchor_[2];
  std::vector<Blade> blades_;
  std::array<Finger, 4> fingers_{};
  glm::vec2 size_{1280, 800};
  bool magic_ = true, locked_ = false, grid_ = false;
  int reorient_ = -1, blooms_ = 0;
  std::map<std::tuple<Rule, int, bool>, int> rules_;  // (rule, blade, of_family) -> its condition
  std::vector<Leaving> leaving_;  // blades a reload removed, flying off screen
  Flight relayout_;               // the cover, flying to a reload's new layout
  std::array<glm::vec2, 2> flinch_from_{};  // the cover's ends when a tear was armed: the jerk springs back there
  bool armed_ = false, flinched_ = false;   // a tear armed; a blade torn off since the cover was gripped
};

}  // namespace fandeck
