#include "daemon/run_schedule.h"

#include <time.h>

#include <algorithm>
#include <cerrno>

namespace fandeck {

std::int64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

void Schedule::begin(std::int64_t now_us) {
  fds_.clear();
  now_us_ = now_us;
  deadline_us_ = -1;
}

int Schedule::watch(int fd, short events) {
  fds_.push_back({fd, events, 0});
  return static_cast<int>(fds_.size()) - 1;
}

void Schedule::watch_all(const std::vector<pollfd>& fds) { fds_.insert(fds_.end(), fds.begin(), fds.end()); }

void Schedule::wake_by(std::int64_t t_us) {
  if (deadline_us_ < 0 || t_us < deadline_us_) deadline_us_ = t_us;
}

void Schedule::wait() {
  int timeout_ms = -1;
  if (deadline_us_ >= 0) {
    // Rounded up: waking a millisecond early would only spin round again.
    const std::int64_t ms = (deadline_us_ - now_us_ + 999) / 1000;
    timeout_ms = static_cast<int>(std::clamp<std::int64_t>(ms, 0, 24 * 3600 * 1000));
  }
  if (::poll(fds_.data(), fds_.size(), timeout_ms) < 0 && errno != EINTR)
    for (pollfd& p : fds_) p.revents = 0;
  now_us_ = monotonic_us();
}

bool Schedule::ready(int slot) const {
  return slot >= 0 && slot < static_cast<int>(fds_.size()) && (fds_[slot].revents & (POLLIN | POLLHUP | POLLERR));
}

bool Every::due(std::int64_t now_us) {
  if (now_us < next_us_) return false;
  next_us_ = now_us + period_us_;
  return true;
}

}  // namespace fandeck
