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
#include "gestures/recognizer.h"
#include "physics/fan.h"
#include "renderer/overlay.h"

namespace fandeck {

struct TableOptions {
  int width = 1920, height = 1080;  // screen pixels
  // libinput's layout [a b c; d e f] on normalised coordinates:
  // x' = a x + b y + c, y' = d x + e y + f. Identity: full-screen mapping.
  std::array<double, 6> calibration{1, 0, 0, 0, 1, 0};
  RecognizerConfig gestures;
  FanParams fan;
  Catalogue catalogue = demo_catalogue();
};

class Table {
 public:
  explicit Table(const TableOptions& options);

  // Advances to the frame's time (timeouts, physics), then applies it.
  void feed(const TouchFrame& frame);
  // Fires the recogniser's timeouts and steps the fan up to t_us.
  void advance_to(std::int64_t t_us);
  // Nothing moves, nobody touches, no timeout is pending: stop stepping.
  bool at_rest() const;
  std::optional<std::int64_t> next_deadline() const { return recognizer_->next_deadline(); }
  std::int64_t now_us() const { return now_us_; }

  void resize(int width, int height);
  // A reloaded configuration: the fan starts afresh with it (touches in
  // progress end; a reload is an operator's action, not a user's).
  void reconfigure(const TableOptions& options);
  FanSnapshot snapshot() const { return fan_->snapshot(); }
  Fan& fan() { return *fan_; }
  Overlay overlay() const;  // touch points and the last gesture, for the debug layer

  // Called for every gesture (the control socket's `subscribe`).
  std::function<void(const Gesture&)> on_gesture;

 private:
  void build();
  glm::vec2 to_screen(double nx, double ny) const;
  void handle(std::vector<Gesture>& gestures);

  TableOptions options_;
  std::unique_ptr<Fan> fan_;
  std::unique_ptr<Binding> binding_;
  std::unique_ptr<Recognizer> recognizer_;
  std::int64_t now_us_ = 0;
  bool started_ = false;
  // Rest as seen from outside: no position changed for a while. The
  // engine's own sleep flag can stay off with nothing moving (a particle
  // re-woken each step), and the daemon must idle all the same.
  std::uint64_t last_hash_ = 0;
  std::int64_t still_since_us_ = 0;
  std::vector<OverlayTouch> touches_;
  std::string last_gesture_;
};

}  // namespace fandeck
