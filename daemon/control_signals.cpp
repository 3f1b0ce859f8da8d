#include "daemon/control_signals.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <system_error>

namespace fandeck {
namespace {

// State the handler may touch: lock-free atomics and a plain fd only.
std::atomic<int> g_write_fd{-1};
std::atomic<bool> g_pending[NSIG];
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int signal) {
  const int saved_errno = errno;
  if (signal > 0 && signal < NSIG) g_pending[signal].store(true);
  const int fd = g_write_fd.load();
  if (fd >= 0) {
    const char byte = static_cast<char>(signal);
    // A full pipe already means "wake up"; the flag carries the signal.
    [[maybe_unused]] ssize_t n = write(fd, &byte, 1);
  }
  errno = saved_errno;
}

[[noreturn]] void fail(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

SignalPipe::SignalPipe(std::initializer_list<int> signals) : signals_(signals) {
  if (g_write_fd.load() >= 0) {
    errno = EBUSY;
    fail("SignalPipe: one already exists");
  }
  int fds[2];
  if (pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) fail("SignalPipe: pipe2");
  read_fd_ = fds[0];
  write_fd_ = fds[1];
  g_write_fd.store(write_fd_);
  for (int s : signals_) {
    g_pending[s].store(false);
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    struct sigaction old {};
    if (sigaction(s, &sa, &old) != 0) {
      const int e = errno;
      release();
      errno = e;
      fail("SignalPipe: sigaction");
    }
    saved_.push_back(old);
  }
}

SignalPipe::~SignalPipe() { release(); }

void SignalPipe::release() {
  for (std::size_t i = 0; i < saved_.size(); ++i) sigaction(signals_[i], &saved_[i], nullptr);
  saved_.clear();
  g_write_fd.store(-1);
  if (read_fd_ >= 0) close(read_fd_);
  if (write_fd_ >= 0) close(write_fd_);
  read_fd_ = write_fd_ = -1;
}

bool SignalPipe::take(int signal) {
  char buf[64];
  while (read(read_fd_, buf, sizeof buf) > 0) {
  }
  if (signal <= 0 || signal >= NSIG) return false;
  return g_pending[signal].exchange(false);
}

}  // namespace fandeck
