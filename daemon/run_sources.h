// Sources: the run loop's part that owns the touchscreens. It opens the
// configured source, retries once a second while none is there (hot-plug),
// and feeds what it reads to the tables.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <vector>

#include "daemon/config.h"
#include "daemon/touch_source.h"

namespace fandeck {

class Metrics;
class Schedule;
class Tables;

// The configured touch source, or nullptr (logged) when it cannot be opened.
std::unique_ptr<TouchSource> open_touch(const TouchSettings& settings, std::ostream& log);

class Sources {
 public:
  Sources(const TouchSettings& settings, std::ostream& log);
  ~Sources();

  // Opens a missing source when its retry is due; watches the open one.
  void watch(Schedule& schedule);
  // Reads whatever is ready and feeds it to the tables. Returns the last
  // frame's time (the kernel's stamp, CLOCK_MONOTONIC), or -1 for none.
  std::int64_t dispatch(const Schedule& schedule, Tables& tables);
  // Touchscreens appearing and going away counted into `metrics`.
  void report_to(Metrics& metrics) { metrics_ = &metrics; }

 private:
  void retry(std::int64_t now_us);

  TouchSettings settings_;
  std::ostream& log_;
  std::unique_ptr<TouchSource> touch_;
  std::int64_t next_retry_us_ = 0;
  bool said_waiting_ = false;
  bool unread_ = false;  // opened and not read yet
  int slot_ = -1;
  std::vector<TouchFrame> frames_;
  bool was_connected_ = false;
  Metrics* metrics_ = nullptr;
};

}  // namespace fandeck
