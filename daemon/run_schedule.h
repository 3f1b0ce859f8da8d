// Schedule: the run loop's one poll() and its timers.
//
// Each round, every part of the loop says which descriptors it waits on
// (watch) and by when it must run again (wake_by); wait() sleeps in one
// poll() until the first of them. Time is CLOCK_MONOTONIC microseconds, the
// clock of the kernel's input timestamps, so touch times and timers compare.
// A new timer (a blanking deadline, a metrics file, a retry) is one
// wake_by() in the part that owns it.
#pragma once

#include <poll.h>

#include <cstdint>
#include <vector>

namespace fandeck {

std::int64_t monotonic_us();

class Schedule {
 public:
  // Starts a round at `now_us`: no descriptors, no deadline.
  void begin(std::int64_t now_us);
  // Adds a descriptor; returns its slot for ready().
  int watch(int fd, short events = POLLIN);
  // Adds descriptors that hand the whole set back (ControlServer::handle_ready).
  void watch_all(const std::vector<pollfd>& fds);
  // Wake by `t_us` at the latest (in the past: at once).
  void wake_by(std::int64_t t_us);
  // Sleeps until a descriptor is ready or the earliest deadline; then now()
  // is the time it woke.
  void wait();

  std::int64_t now() const { return now_us_; }
  bool ready(int slot) const;
  const std::vector<pollfd>& fds() const { return fds_; }

 private:
  std::vector<pollfd> fds_;
  std::int64_t now_us_ = 0;
  std::int64_t deadline_us_ = -1;  // -1: none, sleep until a descriptor
};

// A timer that comes round every `period_us` (a retry, a file rewrite).
class Every {
 public:
  explicit Every(std::int64_t period_us) : period_us_(period_us) {}
  // True once per period; the first call is due at once.
  bool due(std::int64_t now_us);
  std::int64_t next_us() const { return next_us_; }

 private:
  std::int64_t period_us_;
  std::int64_t next_us_ = 0;
};

}  // namespace fandeck
