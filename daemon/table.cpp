#include "daemon/table.h"

namespace fandeck {

Table::Table(const TableOptions& options) : options_(options) { build(); }

void Table::reconfigure(const TableOptions& options) {
  // Against the fan's own params: a window resized since keeps the old
  // layout's (Table::resize), and the reload then flies it to the new one.
  const bool same_fan = options.fan == fan_->params() && options.catalogue == options_.catalogue;
  const bool same_size = options.width == options_.width && options.height == options_.height;
  const bool same_input = same_fan && options.gestures == options_.gestures &&
                          options.calibration == options_.calibration && options.rotation.degrees == options_.rotation.degrees;
  options_ = options;
  if (same_input && same_size) return;  // kiosk, TUIO and the like: the table is as it was
  mapping_ = compose(options_.rotation.to_logical(), options_.calibration);
  if (same_fan) {  // gestures or the touch mapping: the fan itself stays, bit for bit, its fingers let go
    if (!same_size) fan_->resize(static_cast<float>(options_.width), static_cast<float>(options_.height), fan_now_us());
    fan_->release_all(fan_now_us());
    if (!same_size) poke();
  } else {  // the new fan takes over the running one's state (physics/fan_adopt.cpp), its clock from now
    const std::unique_ptr<Fan> old = std::move(fan_);
    fan_ = std::make_unique<Fan>(*old, options_.catalogue, options_.fan);
    fan_->resize(static_cast<float>(options_.width), static_cast<float>(options_.height), 0);
    skew_us_ = now_us_;
    poke();
  }
  connect();
}

void Table::build() {
  mapping_ = compose(options_.rotation.to_logical(), options_.calibration);
  fan_ = std::make_unique<Fan>(options_.catalogue, options_.fan);
  fan_->resize(static_cast<float>(options_.width), static_cast<float>(options_.height), 0);
  // A new fan settles into its layout before anyone sees it (at most 3 s
  // of its own time); its clock then runs behind the events' by now.
  std::int64_t settled = 0;
  for (; settled < 3'000'000 && !fan_->at_rest(); settled += 50'000) fan_->advance_to(settled);
  skew_us_ = now_us_ - settled;
  connect();
}

// A new binding and recogniser on the fan: touches in progress are forgotten.
void Table::connect() {
  binding_ = std::make_unique<Binding>(*fan_);
  // Touches land on whatever part of the fan is under them at that moment.
  HitTest hit = [this](const Contact& c) { return part_code(fan_->hit_test(to_screen(c.nx, c.ny))); };
  recognizer_ = std::make_unique<Recognizer>(options_.gestures, hit, bindings_of);
  touches_.clear();
}

glm::vec2 Table::to_screen(double nx, double ny) const {
  const auto& m = mapping_;
  const double x = m[0] * nx + m[1] * ny + m[2], y = m[3] * nx + m[4] * ny + m[5];
  return {static_cast<float>(x * options_.width), static_cast<float>(y * options_.height)};
}

void Table::handle(std::vector<Gesture>& gestures) {
  const glm::vec2 screen{static_cast<float>(options_.width), static_cast<float>(options_.height)};
  for (Gesture& g : gestures) {
    // The recogniser works in the panel's normalised space; the fan in
    // screen pixels: map both positions through the calibration and rotation.
    glm::vec2 p = to_screen(g.nx, g.ny), p0 = to_screen(g.nx0, g.ny0);
    const auto& m = mapping_;
    const double vx = m[0] * g.vnx_s + m[1] * g.vny_s, vy = m[3] * g.vnx_s + m[4] * g.vny_s;
    g.nx = p.x / screen.x;
    g.ny = p.y / screen.y;
    g.nx0 = p0.x / screen.x;
    g.ny0 = p0.y / screen.y;
    g.vnx_s = vx;
    g.vny_s = vy;
    binding_->apply(g, screen, fan_time(g.t_us));
    poke();
    last_gesture_ = std::string(to_string(g.type));
    if (on_gesture) on_gesture(g);
  }
  gestures.clear();
}

void Table::advance_to(std::int64_t t_us) {
  if (!started_) {  // the events' clock starts with the first event
    started_ = true;
    skew_us_ += t_us - now_us_;
    now_us_ = t_us;
  }
  if (t_us < now_us_) return;  // time never runs backwards
  std::vector<Gesture> out;
  for (int guard = 0; guard < 1000; ++guard) {
    auto d = recognizer_->next_deadline();
    if (!d || *d > t_us) break;
    step_to(*d);
    recognizer_->tick(*d, out);
    handle(out);
  }
  step_to(t_us);
}

void Table::step_to(std::int64_t t_us) {
  // Rest is looked for only every rest_grid_us of the fan's own clock: where
  // idle time starts being skipped must not depend on how the caller chunks
  // time (a replay at 30 or 125 frames a second, the live loop), or the
  // same events would end in different states.
  constexpr std::int64_t rest_grid_us = 10'000;
  // Further behind than this is a stall (a clock jump): one call, and the
  // world's own catch-up bound decides what is stepped and what skipped.
  constexpr std::int64_t stall_us = 10'000'000;
  while (now_us_ < t_us) {
    const std::int64_t fan_now = fan_now_us();
    if (fan_now % rest_grid_us == 0 && at_rest()) {
      skew_us_ += t_us - now_us_;
      now_us_ = t_us;
      return;
    }
    if (t_us - now_us_ > stall_us) {
      now_us_ = t_us;
      fan_->advance_to(fan_now_us());
      return;
    }
    const std::int64_t next = (fan_now / rest_grid_us + 1) * rest_grid_us;
    now_us_ = std::min(t_us, next + skew_us_);
    fan_->advance_to(fan_now_us());
  }
}

void Table::feed(const TouchFrame& frame) {
  advance_to(frame.t_us);
  touches_.clear();
  std::vector<Gesture> out;
  recognizer_->feed(frame, out);
  // Positions first (so grips see where fingers are), lifts after the
  // gestures (so a release is handled before the finger is forgotten).
  for (const Contact& c : frame.contacts) {
    glm::vec2 p = to_screen(c.nx, c.ny);
    if (c.state != ContactState::up)
      binding_->track(c, p, c.state == ContactState::down ? part_code(fan_->hit_test(p)) : -1, fan_time(frame.t_us));
    if (c.state != ContactState::up && !c.palm) touches_.push_back({c.id, p});
  }
  handle(out);
  for (const Contact& c : frame.contacts)
    if (c.state == ContactState::up) binding_->track(c, to_screen(c.nx, c.ny), -1, fan_time(frame.t_us));
  binding_->frame(fan_time(frame.t_us));
}

bool Table::at_rest() const {
  return now_us_ >= busy_until_us_ && touches_.empty() && recognizer_->tracked_contacts() == 0 &&
         !recognizer_->next_deadline() && fan_->at_rest();
}

void Table::resize(int width, int height) {
  options_.width = width;
  options_.height = height;
  if (options_.layout) options_.layout->apply(options_.fan, width, height);
  fan_->resize(static_cast<float>(width), static_cast<float>(height), fan_now_us());
  poke();
}

Overlay Table::overlay() const {
  Overlay o;
  o.touches = touches_;
  o.gesture = last_gesture_;
  return o;
}

}  // namespace fandeck
