// gestures::Recognizer: TouchFrames in, Gestures out.
//
// Contacts are grouped by the part they land on (the caller's hit test);
// each group runs one explicit state machine (GroupState, one transition
// function; see gestures/STATE_MACHINE.md), and each part remembers a tap
// that may become a double tap (TapWindow). Thresholds are in millimetres
// (Contact::x_mm/y_mm); every Gesture also carries normalised positions and
// velocities for the screen. Time comes only from the frames and from
// tick(): call tick() when next_deadline() passes so long presses, holds
// and delayed taps fire without a new frame.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_set>
#include <unordered_map>
#include <vector>

#include "gestures/gesture.h"
#include "gestures/recognizer_config.h"
#include "gestures/touch_frame.h"
#include "gestures/velocity_tracker.h"

namespace fandeck {

// What a part responds to. A part without double_tap reports taps at the
// lift; a part with it holds the tap back for the double-tap window.
// Without drag, a moved touch still stops being a tap (and may flick).
struct Bindings {
  bool tap = true, double_tap = true, long_press = true;
  bool drag = true, flick = true, hold2 = true;
  static Bindings all() { return {}; }
  static Bindings none() { return {false, false, false, false, false, false}; }
};

// Part under a landing contact: an opaque int chosen by the caller (e.g. a
// blade index, the cover, -1 for nothing).
using HitTest = std::function<int(const Contact&)>;
using BindingsOf = std::function<Bindings(int part)>;

enum class GroupState : std::uint8_t {
  idle,          // no contact (the group does not exist)
  touch,         // one contact, still within the slop: tap, long press or drag to come
  second_touch,  // as touch, but landing inside a pending tap's window
  drag,          // the lead moved past the slop; never becomes anything else
  long_pressed,  // long press reported; waits for the lift
  two_down,      // two contacts on the part, not yet a hold
  hold2,         // the pair holds the part; reports its translation and rotation
  done,          // decided or cancelled; waits for every contact to lift
};

enum class GroupEvent : std::uint8_t {
  down,                // first contact lands on the part
  join,                // another contact lands on the part
  slop,                // the lead (or one of the pair) moved past the touch slop
  frame,               // a frame in which the group's contacts were listed
  long_press_timeout,  // long_press_ms since the landing
  hold2_timeout,       // hold2_ms since the second contact landed
  lift,                // the lead (or one of the pair) lifted
  cancel,              // a contact of the group was cancelled, lost or became a palm
};

std::string_view to_string(GroupState state);
std::string_view to_string(GroupEvent event);

class Recognizer {
 public:
  // Default hit test: the whole surface is part 0; default bindings: all.
  explicit Recognizer(RecognizerConfig config = {}, HitTest hit_test = {}, BindingsOf bindings = {});

  // Process one frame, appending the gestures it decides to `out`.
  void feed(const TouchFrame& frame, std::vector<Gesture>& out);
  std::vector<Gesture> feed(const TouchFrame& frame);
  // Fire the timeouts due at t_us (a time from the same clock as the frames).
  void tick(std::int64_t t_us, std::vector<Gesture>& out);
  std::vector<Gesture> tick(std::int64_t t_us);
  // The earliest time a tick would emit something, if any.
  std::optional<std::int64_t> next_deadline() const;

  // Drop every contact and pending tap without emitting anything.
  void reset();

  // Introspection for tests and debug overlays.
  std::optional<GroupState> state_of(int part) const;
  bool tap_pending(int part) const;
  std::size_t tracked_contacts() const { return tracks_.size(); }
  // Contacts down on a part now, whatever their group decided (e.g. "the
  // cover is held" while a blade is pulled away).
  std::size_t contacts_on(int part) const;

  const RecognizerConfig& config() const { return config_; }

 private:
  struct Point {
    double x_mm = 0, y_mm = 0, nx = 0, ny = 0;
  };
  struct Track {  // one contact down on the surface
    int part = -1;
    std::int64_t t_down = 0;
    Point down, now;
    VelocityTracker velocity;
  };
  struct PendingTap {  // TapWindow::waiting, one per part
    int part = -1;
    std::int32_t id = 0;
    std::int64_t t_down = 0, t_up = 0;
    Point at;
    bool report = true;  // the part binds tap (else only a double tap counts)
  };
  struct Group {
    int part = -1;
    Bindings bindings;
    GroupState state = GroupState::idle;
    std::vector<std::int32_t> members;  // lead first; then the pair's second; then passengers
    std::int64_t t_start = 0;           // lead landed
    std::int64_t t_second = 0;          // second contact landed
    std::optional<PendingTap> first_tap;  // second_touch: the tap it may complete
    // hold2 reference, taken at hold2_begin
    Point centre0;
    double angle_prev = 0, rotation = 0, distance0 = 1;
    bool alive_this_frame = false;
  };

  void transition(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out);
  void on_touch(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out);
  void on_touch_lift(Group& g, std::int64_t t, std::vector<Gesture>& out);
  void on_drag(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out);
  void on_two_down(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out);
  void on_hold2(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out);
  void cancel_group(Group& g, std::int64_t t, std::vector<Gesture>& out);
  void expire(std::int64_t t, std::vector<Gesture>& out);
  void land(std::int32_t id, const Contact& c, std::int64_t t, std::vector<Gesture>& out);
  void lift(std::int32_t id, bool cancelled, std::int64_t t, std::vector<Gesture>& out);
  Group* group_of_part(int part);
  Group* group_of_contact(std::int32_t id);

  Gesture make_lead(GestureType type, const Group& g, std::int64_t t, const Velocity& v) const;
  Gesture make_pair(GestureType type, Group& g, std::int64_t t, bool begin);
  Gesture make_tap(const PendingTap& tap, std::int64_t t) const;
  void flush_first_tap(Group& g, std::int64_t t, std::vector<Gesture>& out);
  bool past_slop(std::int32_t id) const;
  Velocity release_velocity(std::int32_t id, std::int64_t t) const;
  static Velocity clamp(Velocity v, double max_mm_s);

  RecognizerConfig config_;
  HitTest hit_test_;
  BindingsOf bindings_;
  std::unordered_map<std::int32_t, Track> tracks_;
  std::vector<Group> groups_;            // creation order: deterministic output order
  std::vector<PendingTap> pending_taps_;  // at most one per part
  std::unordered_set<std::int32_t> seen_;   // ids in the current frame
  std::unordered_set<std::int32_t> palms_;  // ids seen as a palm, until they lift
  std::int64_t last_t_ = 0;
  bool started_ = false;
};

}  // namespace fandeck
