// Table: the whole pipeline for one screen, fed TouchFrames and time.
//
//   TouchFrame -> (calibration, screen mapping) -> Recognizer -> Binding -> Fan
//
// `fandeck run` feeds it from a live source, `fandeck replay` from a
// recording; both advance it with the events' own timestamps, so a replay
// at any speed ends in the same state.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>

#include "daemon/binding.h"
#include "daemon/fan_layout.h"
#include "daemon/rotation.h"
#include "gestures/recognizer.h"
#include "physics/fan.h"
#include "renderer/overlay.h"

namespace fandeck {

struct TableOptions {
  int width = 1920, height = 1080;  // the logical (upright) screen, pixels
  // libinput's layout [a b c; d e f] on normalised coordinates:
  // x' = a x + b y + c, y' = d x + e y + f. Identity: full-screen mapping.
  std::array<double, 6> calibration{1, 0, 0, 0, 1, 0};
  // How the picture is turned on the panel: touches, after the panel's
  // calibration, are turned onto the logical screen with it.
  Rotation rotation;
  RecognizerConfig gestures;
  FanParams fan;
  // Where `fan`'s ring and sizes came from (table_options sets it): a new
  // screen size lays them out again. None: `fan` is used as given.
  std::optional<FanLayout> layout;
  Catalogue catalogue = demo_catalogue();
};

class Table {
 public:
  explicit Table(const TableOptions& options);

  // Advances to the frame's time (timeouts, physics), then applies it.
  void feed(const TouchFrame& frame);
  // Fires the recogniser's timeouts and steps the fan up to t_us. While the
  // table rests, time passes without steps: a kiosk may idle for hours, and
  // stepping through them at the next touch would stall it.
  void advance_to(std::int64_t t_us);
  // Nothing moves, nobody touches, no timeout is pending: stop stepping.
  bool at_rest() const;
  std::optional<std::int64_t> next_deadline() const { return recognizer_->next_deadline(); }
  std::int64_t now_us() const { return now_us_; }
  // The fan's clock: the events' clock less the idle time skipped. The
  // table is its one owner; give fan_now_us() to the fan's intents when
  // calling them directly.
  std::int64_t fan_time(std::int64_t events_t_us) const { return events_t_us - skew_us_; }
  std::int64_t fan_now_us() const { return fan_time(now_us_); }

  // Something acted on the fan directly (a control command, a key): keep
  // stepping a while, since the fan only reports motion once it has moved.
  void poke() { busy_until_us_ = now_us_ + 100'000; }

  // The logical screen's new size. The fan keeps its blades where they are
  // (the grid re-flows); the next fan built (go_home, the attract loop) is
  // laid out for the new size, and a reload flies this one there.
  void resize(int width, int height);
  const TableOptions& options() const { return options_; }
  // A panel position (normalised) on the upright screen, normalised: through
  // the calibration and the rotation (what TUIO sends).
  glm::vec2 normalised(double nx, double ny) const {
    const glm::vec2 p = to_screen(nx, ny);
    return {p.x / static_cast<float>(options_.width), p.y / static_cast<float>(options_.height)};
  }
  // A reloaded configuration. The fan keeps what a visitor made of it: the
  // same fan settings and catalogue keep the Fan itself; otherwise a new
  // one takes over its state by label (Fan's carrying constructor: new
  // blades lay in, removed ones fly out, a new layout is flown to). Touches
  // in progress end unless nothing the input goes through changed (a
  // reload is an operator's action, not a user's).
  void reconfigure(const TableOptions& options);
  // The fan back in its home layout, every touch forgotten (the attract
  // loop's start and end).
  void go_home() { build(); }
  FanSnapshot snapshot() const { return fan_->snapshot(); }
  Fan& fan() { return *fan_; }
  Overlay overlay() const;  // touch points and the last gesture, for the debug layer

  // Called for every gesture (the control socket's `subscribe`).
  std::function<void(const Gesture&)> on_gesture;

 private:
  void build();
  void connect();
  glm::vec2 to_screen(double nx, double ny) const;
  void handle(std::vector<Gesture>& gestures);
  void step_to(std::int64_t t_us);  // the fan to t_us, skipping from rest on

  TableOptions options_;
  std::array<double, 6> mapping_;  // panel-normalised -> logical-normalised: calibration, then rotation
  std::unique_ptr<Fan> fan_;
  std::unique_ptr<Binding> binding_;
  std::unique_ptr<Recognizer> recognizer_;
  std::int64_t now_us_ = 0;
  bool started_ = false;
  std::int64_t skew_us_ = 0;  // idle time not simulated (events' clock - fan's clock)
  std::int64_t busy_until_us_ = 0;  // an intent was just given: not at rest before this
  std::vector<OverlayTouch> touches_;
  std::string last_gesture_;
};

}  // namespace fandeck
