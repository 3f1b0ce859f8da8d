#include "gestures/recognizer.h"
#include "gestures/recognizer_time.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fandeck {

using recognizer_time::ms;

namespace {

bool finite(const Contact& c) {
  return std::isfinite(c.x_mm) && std::isfinite(c.y_mm) && std::isfinite(c.nx) && std::isfinite(c.ny);
}

double wrap_angle(double a) {  // to (-pi, pi]
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}

// Timestamps are kept within +-2^62 us (146 000 years) so that adding a
// timeout can never overflow, whatever a bad trace says.
constexpr std::int64_t time_limit = std::int64_t{1} << 62;
std::int64_t sane_time(std::int64_t t) { return std::clamp(t, -time_limit, time_limit); }

}  // namespace

std::string_view to_string(GroupState state) {
  switch (state) {
    case GroupState::idle: return "idle";
    case GroupState::touch: return "touch";
    case GroupState::second_touch: return "second_touch";
    case GroupState::drag: return "drag";
    case GroupState::long_pressed: return "long_pressed";
    case GroupState::two_down: return "two_down";
    case GroupState::hold2: return "hold2";
    case GroupState::done: return "done";
  }
  return "unknown";
}

std::string_view to_string(GroupEvent event) {
  switch (event) {
    case GroupEvent::down: return "down";
    case GroupEvent::join: return "join";
    case GroupEvent::slop: return "slop";
    case GroupEvent::frame: return "frame";
    case GroupEvent::long_press_timeout: return "long_press_timeout";
    case GroupEvent::hold2_timeout: return "hold2_timeout";
    case GroupEvent::lift: return "lift";
    case GroupEvent::cancel: return "cancel";
  }
  return "unknown";
}

Recognizer::Recognizer(RecognizerConfig config, HitTest hit_test, BindingsOf bindings)
    : config_(config), hit_test_(std::move(hit_test)), bindings_(std::move(bindings)) {}

std::vector<Gesture> Recognizer::feed(const TouchFrame& frame) {
  std::vector<Gesture> out;
  feed(frame, out);
  return out;
}

std::vector<Gesture> Recognizer::tick(std::int64_t t_us) {
  std::vector<Gesture> out;
  tick(t_us, out);
  return out;
}

void Recognizer::reset() {
  tracks_.clear();
  palms_.clear();
  groups_.clear();
  pending_taps_.clear();
}

void Recognizer::tick(std::int64_t t_us, std::vector<Gesture>& out) {
  t_us = sane_time(t_us);
  if (started_ && t_us < last_t_) return;  // the clock never runs backwards
  last_t_ = t_us;
  started_ = true;
  expire(t_us, out);
}

void Recognizer::feed(const TouchFrame& frame, std::vector<Gesture>& out) {
  // Timestamps that go backwards (across devices, after a resync) are held
  // at the newest time seen, so durations never turn negative.
  const std::int64_t t = started_ ? std::max(sane_time(frame.t_us), last_t_) : sane_time(frame.t_us);
  last_t_ = t;
  started_ = true;
  expire(t, out);

  for (Group& g : groups_) g.alive_this_frame = false;
  seen_.clear();
  for (const Contact& c : frame.contacts) {
    if (!seen_.insert(c.id).second) continue;  // a duplicated id: keep the first
    auto it = tracks_.find(c.id);
    const bool tracked = it != tracks_.end();
    // A palm is never a gesture, and stays ignored for the rest of its
    // life even if the flag flickers off; a finger that becomes a palm is
    // cancelled.
    if (c.palm || palms_.contains(c.id)) {
      if (tracked) lift(c.id, true, t, out);
      if (c.state == ContactState::up)
        palms_.erase(c.id);
      else
        palms_.insert(c.id);
      continue;
    }
    if (c.state == ContactState::up) {
      if (tracked) lift(c.id, c.cancelled, t, out);
      continue;
    }
    if (!tracked) {
      if (finite(c)) land(c.id, c, t, out);
      continue;
    }
    Track& track = it->second;
    if (finite(c)) {
      track.now = {c.x_mm, c.y_mm, c.nx, c.ny};
      track.velocity.add(t, c.x_mm, c.y_mm, c.nx, c.ny);
    }
    if (Group* g = group_of_contact(c.id)) g->alive_this_frame = true;
  }

  // A contact that is no longer listed was lost without an up: cancel it.
  std::vector<std::int32_t> lost;
  for (const auto& [id, track] : tracks_)
    if (!seen_.contains(id)) lost.push_back(id);
  std::sort(lost.begin(), lost.end());
  for (std::int32_t id : lost) lift(id, true, t, out);
  std::erase_if(palms_, [this](std::int32_t id) { return !seen_.contains(id); });

  for (std::size_t i = 0; i < groups_.size(); ++i) {
    Group& g = groups_[i];
    if (!g.alive_this_frame) continue;
    // The frame that begins a drag or hold reports only the begin.
    if ((g.state == GroupState::touch || g.state == GroupState::second_touch) && past_slop(g.members[0]))
      transition(g, GroupEvent::slop, t, out);
    else if (g.state == GroupState::two_down && (past_slop(g.members[0]) || past_slop(g.members[1])))
      transition(g, GroupEvent::slop, t, out);
    else
      transition(g, GroupEvent::frame, t, out);
  }
  std::erase_if(groups_, [](const Group& g) { return g.members.empty(); });
}

Recognizer::Group* Recognizer::group_of_part(int part) {
  for (Group& g : groups_)
    if (g.part == part && g.state != GroupState::done) return &g;
  return nullptr;
}

Recognizer::Group* Recognizer::group_of_contact(std::int32_t id) {
  for (Group& g : groups_)
    if (std::find(g.members.begin(), g.members.end(), id) != g.members.end()) return &g;
  return nullptr;
}

void Recognizer::land(std::int32_t id, const Contact& c, std::int64_t t, std::vector<Gesture>& out) {
  const int part = hit_test_ ? hit_test_(c) : 0;
  Track track{part, t, {}, {}, VelocityTracker(config_.velocity)};
  track.down = track.now = {c.x_mm, c.y_mm, c.nx, c.ny};
  track.velocity.add(t, c.x_mm, c.y_mm, c.nx, c.ny);
  tracks_.insert_or_assign(id, std::move(track));

  if (Group* g = group_of_part(part)) {
    g->members.push_back(id);
    g->alive_this_frame = true;
    transition(*g, GroupEvent::join, t, out);
    return;
  }

  Group g;
  g.part = part;
  g.bindings = bindings_ ? bindings_(part) : Bindings::all();
  g.members = {id};
  g.t_start = t;
  g.alive_this_frame = true;
  // TapWindow: a pending tap on this part either pairs with this landing or
  // is reported now, since nothing else can complete it.
  auto pending = std::find_if(pending_taps_.begin(), pending_taps_.end(),
                              [part](const PendingTap& p) { return p.part == part; });
  if (pending != pending_taps_.end()) {
    const std::int64_t gap = t - pending->t_up;
    const double dx = c.x_mm - pending->at.x_mm, dy = c.y_mm - pending->at.y_mm;
    const double slop = config_.double_tap_slop_mm;
    if (g.bindings.double_tap && gap >= ms(config_.double_tap_min_ms) && gap <= ms(config_.double_tap_ms) &&
        dx * dx + dy * dy <= slop * slop) {
      g.first_tap = *pending;
    } else if (pending->report) {
      out.push_back(make_tap(*pending, t));
    }
    pending_taps_.erase(pending);
  }
  groups_.push_back(std::move(g));
  transition(groups_.back(), GroupEvent::down, t, out);
}

void Recognizer::lift(std::int32_t id, bool cancelled, std::int64_t t, std::vector<Gesture>& out) {
  if (Group* g = group_of_contact(id)) {
    const bool pair = g->state == GroupState::two_down || g->state == GroupState::hold2;
    const bool member = g->members[0] == id || (pair && g->members.size() > 1 && g->members[1] == id);
    if (cancelled)
      transition(*g, GroupEvent::cancel, t, out);
    else if (member)
      transition(*g, GroupEvent::lift, t, out);
    std::erase(g->members, id);
  }
  tracks_.erase(id);
}

bool Recognizer::past_slop(std::int32_t id) const {
  const Track& tr = tracks_.at(id);
  const double dx = tr.now.x_mm - tr.down.x_mm, dy = tr.now.y_mm - tr.down.y_mm;
  return dx * dx + dy * dy > config_.touch_slop_mm * config_.touch_slop_mm;
}

Velocity Recognizer::clamp(Velocity v, double max_mm_s) {
  const double speed = std::hypot(v.x_mm_s, v.y_mm_s);
  if (speed > max_mm_s && speed > 0) {
    const double k = max_mm_s / speed;
    v.x_mm_s *= k;
    v.y_mm_s *= k;
    v.nx_s *= k;
    v.ny_s *= k;
  }
  return v;
}

Velocity Recognizer::release_velocity(std::int32_t id, std::int64_t t) const {
  return clamp(tracks_.at(id).velocity.at_release(t), config_.max_flick_mm_s);
}

Gesture Recognizer::make_tap(const PendingTap& tap, std::int64_t t) const {
  Gesture out;
  out.type = GestureType::tap;
  out.t_us = t;
  out.t_start_us = tap.t_down;
  out.part = tap.part;
  out.contacts = {tap.id};
  out.x_mm = out.x0_mm = tap.at.x_mm;
  out.y_mm = out.y0_mm = tap.at.y_mm;
  out.nx = out.nx0 = tap.at.nx;
  out.ny = out.ny0 = tap.at.ny;
  return out;
}

Gesture Recognizer::make_lead(GestureType type, const Group& g, std::int64_t t, const Velocity& v) const {
  const Track& tr = tracks_.at(g.members[0]);
  Gesture out;
  out.type = type;
  out.t_us = t;
  out.t_start_us = g.t_start;
  out.part = g.part;
  out.contacts = {g.members[0]};
  out.x_mm = tr.now.x_mm;
  out.y_mm = tr.now.y_mm;
  out.nx = tr.now.nx;
  out.ny = tr.now.ny;
  out.x0_mm = tr.down.x_mm;
  out.y0_mm = tr.down.y_mm;
  out.nx0 = tr.down.nx;
  out.ny0 = tr.down.ny;
  out.vx_mm_s = v.x_mm_s;
  out.vy_mm_s = v.y_mm_s;
  out.vnx_s = v.nx_s;
  out.vny_s = v.ny_s;
  return out;
}

Gesture Recognizer::make_pair(GestureType type, Group& g, std::int64_t t, bool begin) {
  const Track& a = tracks_.at(g.members[0]);
  const Track& b = tracks_.at(g.members[1]);
  const Point centre{(a.now.x_mm + b.now.x_mm) / 2, (a.now.y_mm + b.now.y_mm) / 2, (a.now.nx + b.now.nx) / 2,
                     (a.now.ny + b.now.ny) / 2};
  const double angle = std::atan2(b.now.y_mm - a.now.y_mm, b.now.x_mm - a.now.x_mm);
  const double distance = std::hypot(b.now.x_mm - a.now.x_mm, b.now.y_mm - a.now.y_mm);
  if (begin) {
    g.centre0 = centre;
    g.angle_prev = angle;
    g.rotation = 0;
    g.distance0 = std::max(distance, 1e-6);
  } else {
    // Accumulate wrapped steps so a pair turned past half a circle keeps counting.
    g.rotation += wrap_angle(angle - g.angle_prev);
    g.angle_prev = angle;
  }
  const Velocity va = a.velocity.current(t), vb = b.velocity.current(t);
  Gesture out;
  out.type = type;
  out.t_us = t;
  out.t_start_us = g.t_start;
  out.part = g.part;
  out.contacts = {g.members[0], g.members[1]};
  out.x_mm = centre.x_mm;
  out.y_mm = centre.y_mm;
  out.nx = centre.nx;
  out.ny = centre.ny;
  out.x0_mm = g.centre0.x_mm;
  out.y0_mm = g.centre0.y_mm;
  out.nx0 = g.centre0.nx;
  out.ny0 = g.centre0.ny;
  out.vx_mm_s = (va.x_mm_s + vb.x_mm_s) / 2;
  out.vy_mm_s = (va.y_mm_s + vb.y_mm_s) / 2;
  out.vnx_s = (va.nx_s + vb.nx_s) / 2;
  out.vny_s = (va.ny_s + vb.ny_s) / 2;
  out.dx_mm = centre.x_mm - g.centre0.x_mm;
  out.dy_mm = centre.y_mm - g.centre0.y_mm;
  out.dnx = centre.nx - g.centre0.nx;
  out.dny = centre.ny - g.centre0.ny;
  out.rotation_rad = g.rotation;
  out.scale = distance / g.distance0;
  return out;
}

std::optional<std::int64_t> Recognizer::next_deadline() const {
  std::optional<std::int64_t> best;
  auto consider = [&best](std::int64_t t) {
    if (!best || t < *best) best = t;
  };
  // A pending tap expires once the window has strictly passed (a second
  // landing exactly at the window's end still pairs, as on Android).
  for (const PendingTap& p : pending_taps_) consider(p.t_up + ms(config_.double_tap_ms) + 1);
  for (const Group& g : groups_) {
    if ((g.state == GroupState::touch || g.state == GroupState::second_touch) && g.bindings.long_press)
      consider(g.t_start + ms(config_.long_press_ms));
    if (g.state == GroupState::two_down) consider(g.t_second + ms(config_.hold2_ms));
  }
  return best;
}

void Recognizer::expire(std::int64_t t, std::vector<Gesture>& out) {
  // Fire due timeouts in the order they fell due, each at its own time, so
  // the output does not depend on how often tick() is called.
  for (;;) {
    const std::optional<std::int64_t> due = next_deadline();
    if (!due || *due > t) return;
    const std::int64_t when = *due;
    auto p = std::find_if(pending_taps_.begin(), pending_taps_.end(),
                          [&](const PendingTap& q) { return q.t_up + ms(config_.double_tap_ms) + 1 == when; });
    if (p != pending_taps_.end()) {
      if (p->report) out.push_back(make_tap(*p, when));
      pending_taps_.erase(p);
      continue;
    }
    bool fired = false;
    for (Group& g : groups_) {
      if ((g.state == GroupState::touch || g.state == GroupState::second_touch) && g.bindings.long_press &&
          g.t_start + ms(config_.long_press_ms) == when) {
        transition(g, GroupEvent::long_press_timeout, when, out);
        fired = true;
        break;
      }
      if (g.state == GroupState::two_down && g.t_second + ms(config_.hold2_ms) == when) {
        transition(g, GroupEvent::hold2_timeout, when, out);
        fired = true;
        break;
      }
    }
    if (!fired) return;  // cannot happen; never spin
  }
}

std::optional<GroupState> Recognizer::state_of(int part) const {
  std::optional<GroupState> found;
  for (const Group& g : groups_)
    if (g.part == part && (!found || g.state != GroupState::done)) found = g.state;
  return found;
}

std::size_t Recognizer::contacts_on(int part) const {
  return static_cast<std::size_t>(
      std::count_if(tracks_.begin(), tracks_.end(), [part](const auto& kv) { return kv.second.part == part; }));
}

bool Recognizer::tap_pending(int part) const {
  return std::any_of(pending_taps_.begin(), pending_taps_.end(), [part](const PendingTap& p) { return p.part == part; });
}

}  // namespace fandeck
