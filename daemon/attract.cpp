#include "daemon/attract.h"

#include <filesystem>

#include "daemon/table.h"

namespace fandeck {

namespace {

constexpr std::int64_t loop_rest_us = 3'000'000;  // a pause before the loop starts again
constexpr std::int64_t s_to_us(double s) { return static_cast<std::int64_t>(s * 1e6); }

}  // namespace

const char* to_string(Mode m) {
  switch (m) {
    case Mode::attract: return "attract";
    case Mode::blank: return "blank";
    default: return "live";
  }
}

std::string bundled_recording(const std::string& name) {
  for (std::string p : {std::string(FANDECK_SOURCE_DATA) + "/" + name, std::string(FANDECK_INSTALLED_DATA) + "/" + name})
    if (std::filesystem::exists(p)) return p;
  return {};
}

Attract::Attract(const AttractSettings& settings, std::vector<TouchFrame> loop, std::int64_t now_us)
    : settings_(settings), loop_(std::move(loop)), last_touch_us_(now_us) {
  // The loop's own time from 0, so a pass is placed anywhere on the clock.
  if (!loop_.empty()) {
    const std::int64_t t0 = loop_.front().t_us;
    for (TouchFrame& f : loop_) f.t_us -= t0;
  }
}

std::int64_t Attract::loop_span_us() const { return loop_.empty() ? 0 : loop_.back().t_us + loop_rest_us; }

void Attract::enter(Mode m, std::int64_t now_us, Table& table) {
  if (m == mode_) return;
  // Leaving the loop, or starting it: the fan in its home layout, with no
  // recorded finger left on it.
  if (mode_ == Mode::attract || m == Mode::attract) table.go_home();
  mode_ = m;
  loop_start_us_ = now_us;
  next_ = 0;
}

TouchFrame Attract::touch(const TouchFrame& frame, Table& table) {
  last_touch_us_ = frame.t_us;
  if (mode_ != Mode::live) {
    for (const Contact& c : frame.contacts) swallowed_.insert(c.id);
    enter(Mode::live, frame.t_us, table);
  }
  if (swallowed_.empty()) return frame;
  TouchFrame kept{frame.t_us, {}};
  for (const Contact& c : frame.contacts) {
    if (!swallowed_.count(c.id)) kept.contacts.push_back(c);
    else if (c.state == ContactState::up) swallowed_.erase(c.id);
  }
  return kept;
}

void Attract::advance(std::int64_t now_us, Table& table) {
  const std::int64_t idle = now_us - last_touch_us_;
  if (settings_.blank_after_s > 0 && idle >= s_to_us(settings_.blank_after_s)) {
    enter(Mode::blank, now_us, table);
  } else if (mode_ == Mode::live && !loop_.empty() && settings_.attract_after_s > 0 &&
             idle >= s_to_us(settings_.attract_after_s)) {
    enter(Mode::attract, now_us, table);
  }
  if (mode_ != Mode::attract) return;
  for (int pass = 0; pass < 2; ++pass) {
    while (next_ < loop_.size() && loop_start_us_ + loop_[next_].t_us <= now_us) {
      TouchFrame f = loop_[next_++];
      f.t_us += loop_start_us_;
      table.feed(f);
    }
    if (now_us < loop_start_us_ + loop_span_us()) break;
    // Once round: home, and the next pass starts now.
    table.go_home();
    loop_start_us_ = now_us;
    next_ = 0;
  }
}

std::optional<std::int64_t> Attract::next_deadline() const {
  std::optional<std::int64_t> d;
  auto at = [&](std::int64_t t) { if (!d || t < *d) d = t; };
  if (settings_.blank_after_s > 0 && mode_ != Mode::blank) at(last_touch_us_ + s_to_us(settings_.blank_after_s));
  if (mode_ == Mode::live && !loop_.empty() && settings_.attract_after_s > 0)
    at(last_touch_us_ + s_to_us(settings_.attract_after_s));
  if (mode_ == Mode::attract)
    at(next_ < loop_.size() ? loop_start_us_ + loop_[next_].t_us : loop_start_us_ + loop_span_us());
  return d;
}

}  // namespace fandeck
