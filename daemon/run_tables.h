// Tables: the run loop's part that owns the tables (the pipeline from
// touches to the fan, one per screen: one per [[table]] section, or one by
// default) and the running configuration.
//
// Touch frames (each from a source bound to one table) and time come in;
// gestures go out through on_gesture. A configuration reload lands here,
// in one place (apply()), and reaches each table in configure(): whatever
// the new configuration means for a running fan is decided there.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "daemon/attract.h"
#include "daemon/config.h"
#include "daemon/table.h"
#include "daemon/tuio.h"

namespace fandeck {

class Metrics;
class Schedule;

// A table's configuration: the file's, with the [[table]] section's own
// rotation, calibration and catalogue where it has them.
Config table_config(const Config& config, std::size_t table);
// How many tables a configuration has (its [[table]] sections, at least one).
std::size_t table_count(const Config& config);

class Tables {
 public:
  struct Size {
    int width = 0, height = 0;  // an output's pixels (before rotation)
  };
  // One table per output, in [[table]] order. `rotation` >= 0 overrides the
  // configuration's (`fandeck demo --rotation`).
  Tables(LiveConfig& config, const std::vector<Size>& outputs, int rotation, std::ostream& log);

  std::size_t size() const { return slots_.size(); }
  Table& table(std::size_t i = 0) { return *slots_[i].table; }
  const Table& table(std::size_t i = 0) const { return *slots_[i].table; }
  const LiveConfig& config() const { return config_; }
  // The upright screen table i's fan lives on (gesture positions are on it).
  int width(std::size_t i = 0) const { return slots_[i].table->options().width; }
  int height(std::size_t i = 0) const { return slots_[i].table->options().height; }

  // Brings every table to `now_us` before anything acts on it, so a command
  // or a key after an idle spell happens now (at rest this costs nothing).
  // The attract loop and blanking run on the same clock.
  void advance_to(std::int64_t now_us);
  // A person's touch on table i (its touchscreen, the development mouse).
  void feed(std::size_t i, const TouchFrame& frame);
  bool at_rest(std::size_t i) const { return slots_[i].table->at_rest(); }
  Mode mode(std::size_t i = 0) const { return slots_[i].attract->mode(); }
  // The recognisers' timeouts (long press, double tap) and the attract
  // loops' and blankings' times as wake-ups.
  void watch(Schedule& schedule) const;
  // Table i's output has a new size (pixels before rotation).
  void resize(std::size_t i, int width, int height);

  // Re-reads the configuration file; a good one is applied, a bad one is
  // logged and the running configuration kept. Returns the error, or "".
  std::string reload();

  // Touches counted into `metrics` (a person's, not the attract loop's).
  void report_to(Metrics& metrics) { metrics_ = &metrics; }
  // Every gesture of every table, with the table's index (the control
  // socket's `subscribe`).
  void on_gesture(std::function<void(std::size_t table, const Gesture&)> f);

 private:
  // One screen's table and what runs beside it.
  struct Slot {
    Size output;
    std::unique_ptr<Table> table;
    std::unique_ptr<Attract> attract;
    std::unique_ptr<TuioSender> tuio;  // touches out as TUIO 1.1, when [tuio] target is set
  };
  // The reload hook: a newly loaded configuration reaches the tables here.
  void apply(const Config& config);
  // The one place a configuration reaches table i (at start and on reload).
  void configure(std::size_t i, const Config& config);

  TableOptions options(const Config& config, Size output) const;
  std::unique_ptr<Attract> attract(const KioskSettings& k) const;
  std::unique_ptr<TuioSender> tuio(const TuioSettings& t, std::size_t table) const;

  LiveConfig& config_;
  std::ostream& log_;
  int rotation_;
  std::vector<Slot> slots_;
  Metrics* metrics_ = nullptr;
};

}  // namespace fandeck
