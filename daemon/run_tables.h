// Tables: the run loop's part that owns the tables (the pipeline from
// touches to the fan, one per screen) and the running configuration.
//
// Touch frames and time come in; gestures go out through on_gesture. A
// configuration reload lands here, in one place (apply()): whatever the new
// configuration means for a running fan is decided there.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include "daemon/config.h"
#include "daemon/table.h"

namespace fandeck {

class Schedule;

class Tables {
 public:
  Tables(LiveConfig& config, int width, int height, std::ostream& log);

  Table& table() { return *table_; }
  const Table& table() const { return *table_; }
  const LiveConfig& config() const { return config_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Brings every table to `now_us` before anything acts on it, so a command
  // or a key after an idle spell happens now (at rest this costs nothing).
  void advance_to(std::int64_t now_us) { table_->advance_to(now_us); }
  void feed(const TouchFrame& frame) { table_->feed(frame); }
  bool at_rest() const { return table_->at_rest(); }
  // The recognisers' timeouts (long press, double tap) as wake-ups.
  void watch(Schedule& schedule) const;
  void resize(int width, int height);

  // Re-reads the configuration file; a good one is applied, a bad one is
  // logged and the running configuration kept. Returns the error, or "".
  std::string reload();

  // Every gesture of every table (the control socket's `subscribe`).
  void on_gesture(std::function<void(const Gesture&)> f) { table_->on_gesture = std::move(f); }

 private:
  // The reload hook: a newly loaded configuration reaches the tables here.
  void apply(const Config& config);

  LiveConfig& config_;
  std::ostream& log_;
  int width_, height_;
  std::unique_ptr<Table> table_;
};

}  // namespace fandeck
