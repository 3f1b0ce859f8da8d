// The group state machine: every (state, event) pair is handled in
// `transition` and the per-state functions it calls, and nowhere else.
// STATE_MACHINE.md is the same table in prose, with a test per row.
#include <cmath>

#include "gestures/recognizer.h"
#include "gestures/recognizer_time.h"

namespace fandeck {

using recognizer_time::ms;

void Recognizer::flush_first_tap(Group& g, std::int64_t t, std::vector<Gesture>& out) {
  if (g.first_tap && g.first_tap->report) out.push_back(make_tap(*g.first_tap, t));
  g.first_tap.reset();
}

void Recognizer::cancel_group(Group& g, std::int64_t t, std::vector<Gesture>& out) {
  Gesture c = make_lead(GestureType::cancel, g, t, {});
  c.contacts = g.members;
  out.push_back(std::move(c));
  g.state = GroupState::done;
}

void Recognizer::transition(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out) {
  switch (g.state) {
    case GroupState::idle:
      if (event == GroupEvent::down) g.state = g.first_tap ? GroupState::second_touch : GroupState::touch;
      return;
    case GroupState::touch:
    case GroupState::second_touch:
      return on_touch(g, event, t, out);
    case GroupState::drag:
      return on_drag(g, event, t, out);
    case GroupState::long_pressed:
      if (event == GroupEvent::lift) g.state = GroupState::done;
      if (event == GroupEvent::cancel) cancel_group(g, t, out);
      return;
    case GroupState::two_down:
      return on_two_down(g, event, t, out);
    case GroupState::hold2:
      return on_hold2(g, event, t, out);
    case GroupState::done:
      return;
  }
}

void Recognizer::on_touch(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out) {
  const Bindings& b = g.bindings;
  switch (event) {
    case GroupEvent::join:
      flush_first_tap(g, t, out);
      if (b.hold2 && g.members.size() == 2) {
        g.t_second = t;
        g.state = GroupState::two_down;
      } else {
        g.state = GroupState::touch;  // a passenger: the lead decides
      }
      return;
    case GroupEvent::slop:
      flush_first_tap(g, t, out);
      if (b.drag) out.push_back(make_lead(GestureType::drag_begin, g, t, tracks_.at(g.members[0]).velocity.current(t)));
      g.state = GroupState::drag;
      return;
    case GroupEvent::long_press_timeout:
      flush_first_tap(g, t, out);
      out.push_back(make_lead(GestureType::long_press, g, t, {}));
      g.state = GroupState::long_pressed;
      return;
    case GroupEvent::lift:
      on_touch_lift(g, t, out);
      return;
    case GroupEvent::cancel:
      flush_first_tap(g, t, out);  // the first tap was real and complete
      cancel_group(g, t, out);
      return;
    case GroupEvent::down:
    case GroupEvent::frame:
    case GroupEvent::hold2_timeout:
      return;
  }
}

// touch / second_touch, lift: a double tap, a tap (now or once its window
// closes), or nothing when the touch lasted too long.
void Recognizer::on_touch_lift(Group& g, std::int64_t t, std::vector<Gesture>& out) {
  const Bindings& b = g.bindings;
  const bool tap_like = t - g.t_start <= ms(config_.tap_max_ms);
  if (g.first_tap && tap_like) {
    Gesture d = make_tap(*g.first_tap, t);
    d.type = GestureType::double_tap;
    d.contacts.push_back(g.members[0]);
    out.push_back(std::move(d));
    g.first_tap.reset();
  } else if (tap_like && (b.tap || b.double_tap)) {
    const Track& tr = tracks_.at(g.members[0]);
    const PendingTap tap{g.part, g.members[0], g.t_start, t, tr.down, b.tap};
    if (b.double_tap)
      pending_taps_.push_back(tap);  // TapWindow: waiting
    else
      out.push_back(make_tap(tap, t));
  } else {
    flush_first_tap(g, t, out);
  }
  g.state = GroupState::done;
}

void Recognizer::on_drag(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out) {
  const Bindings& b = g.bindings;
  switch (event) {
    case GroupEvent::frame:
      if (b.drag) out.push_back(make_lead(GestureType::drag_move, g, t, tracks_.at(g.members[0]).velocity.current(t)));
      return;
    case GroupEvent::lift: {
      // Sequence at a release: drag_end (with the release velocity,
      // zero if the finger had stopped), then flick if fast enough.
      const Velocity v = release_velocity(g.members[0], t);
      if (b.drag) out.push_back(make_lead(GestureType::drag_end, g, t, v));
      if (b.flick && std::hypot(v.x_mm_s, v.y_mm_s) >= config_.min_flick_mm_s)
        out.push_back(make_lead(GestureType::flick, g, t, v));
      g.state = GroupState::done;
      return;
    }
    case GroupEvent::cancel:
      cancel_group(g, t, out);
      return;
    default:
      return;  // a drag is never reclassified: joins are passengers
  }
}

void Recognizer::on_two_down(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out) {
  switch (event) {
    case GroupEvent::hold2_timeout:
    case GroupEvent::slop:
      out.push_back(make_pair(GestureType::hold2_begin, g, t, true));
      g.state = GroupState::hold2;
      return;
    case GroupEvent::lift:
      g.state = GroupState::done;  // two fingers briefly down: nothing
      return;
    case GroupEvent::cancel:
      cancel_group(g, t, out);
      return;
    default:
      return;
  }
}

void Recognizer::on_hold2(Group& g, GroupEvent event, std::int64_t t, std::vector<Gesture>& out) {
  switch (event) {
    case GroupEvent::frame:
      out.push_back(make_pair(GestureType::hold2_move, g, t, false));
      return;
    case GroupEvent::lift:
      out.push_back(make_pair(GestureType::hold2_end, g, t, false));
      g.state = GroupState::done;
      return;
    case GroupEvent::cancel: {
      Gesture c = make_pair(GestureType::cancel, g, t, false);
      c.contacts = g.members;
      out.push_back(std::move(c));
      g.state = GroupState::done;
      return;
    }
    default:
      return;
  }
}

}  // namespace fandeck
