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

#include "daemon/attract.h"
#include "daemon/config.h"
#include "daemon/table.h"
#include "daemon/tuio.h"

namespace fandeck {

class Metrics;
class Schedule;

class Tables {
 public:
  // `rotation` >= 0 overrides the configuration's (`fandeck demo --rotation`).
  Tables(LiveConfig& config, int width, int height, int rotation, std::ostream& log);

  Table& table() { return *table_; }
  const Table& table() const { return *table_; }
  const LiveConfig& config() const { return config_; }
  // The upright screen the fans live on (gesture positions are on it).
  int width() const { return table_->options().width; }
  int height() const { return table_->options().height; }

  // Brings every table to `now_us` before anything acts on it, so a command
  // or a key after an idle spell happens now (at rest this costs nothing).
  // The attract loop and blanking run on the same clock.
  void advance_to(std::int64_t now_us);
  // A person's touch (a touchscreen, the development mouse).
  void feed(const TouchFrame& frame);
  bool at_rest() const { return table_->at_rest(); }
  Mode mode() const { return attract_->mode(); }
  // The recognisers' timeouts (long press, double tap) and the attract
  // loop's and blanking's times as wake-ups.
  void watch(Schedule& schedule) const;
  // The output's new size (pixels before rotation).
  void resize(int width, int height);

  // Re-reads the configuration file; a good one is applied, a bad one is
  // logged and the running configuration kept. Returns the error, or "".
  std::string reload();

  // Touches counted into `metrics` (a person's, not the attract loop's).
  void report_to(Metrics& metrics) { metrics_ = &metrics; }
  // Every gesture of every table (the control socket's `subscribe`).
  void on_gesture(std::function<void(const Gesture&)> f) { table_->on_gesture = std::move(f); }

 private:
  // The reload hook: a newly loaded configuration reaches the tables here.
  void apply(const Config& config);

  LiveConfig& config_;
  std::ostream& log_;
  TableOptions options(const Config& config) const;
  std::unique_ptr<Attract> attract(const KioskSettings& k) const;
  std::unique_ptr<TuioSender> tuio(const TuioSettings& t) const;

  int width_, height_;  // the output's pixels
  int rotation_;
  std::unique_ptr<Table> table_;
  std::unique_ptr<Attract> attract_;
  Metrics* metrics_ = nullptr;
  std::unique_ptr<TuioSender> tuio_;  // touches out as TUIO 1.1, when [tuio] target is set
};

}  // namespace fandeck
