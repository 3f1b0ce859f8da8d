#include "daemon/live_input.h"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <vector>

#include "daemon/cli_input.h"
#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"

namespace fandeck {

namespace {

std::int64_t monotonic_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000 + ts.tv_nsec / 1'000'000;
}

// SIGINT and SIGTERM as a readable fd, for as long as this lives.
class SignalFd {
 public:
  SignalFd() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    sigprocmask(SIG_BLOCK, &set_, &old_);
    fd_ = signalfd(-1, &set_, SFD_CLOEXEC | SFD_NONBLOCK);
  }
  ~SignalFd() {
    if (fd_ >= 0) ::close(fd_);
    sigprocmask(SIG_SETMASK, &old_, nullptr);
  }
  int fd() const { return fd_; }

 private:
  sigset_t set_{}, old_{};
  int fd_ = -1;
};

}  // namespace

std::unique_ptr<TouchSource> open_live(const LiveArgs& a) {
  DecoderOptions opt;
  if (!a.surface.empty() && !parse_size(a.surface, opt.surface_mm.width_mm, opt.surface_mm.height_mm))
    throw InputError("--surface-mm", "must be WxH in millimetres, got '" + a.surface + "'");
  if (!a.device.empty()) {
    opt.source = a.device;
    return std::make_unique<EvdevSource>(a.device, opt);
  }
  return std::make_unique<LibinputSource>(a.seat, opt.surface_mm);
}

LiveEnd read_live(TouchSource& src, double seconds, const std::function<void(const TouchFrame&)>& each,
                  const std::function<bool()>& ready) {
  SignalFd signals;
  const std::int64_t end_ms = seconds > 0 ? monotonic_ms() + static_cast<std::int64_t>(std::llround(seconds * 1000)) : 0;
  bool had_device = false;
  std::vector<TouchFrame> frames;
  // libinput queues the devices it found when it started without making its
  // fd readable: read once before waiting.
  src.read(frames);
  for (const TouchFrame& f : frames) each(f);
  for (;;) {
    if (!had_device && src.connected()) {
      had_device = true;
      if (ready && ready()) return LiveEnd::stopped;
    }
    int timeout = -1;
    if (end_ms) {
      const std::int64_t left = end_ms - monotonic_ms();
      if (left <= 0) return LiveEnd::time_up;
      timeout = static_cast<int>(left);
    }
    pollfd p[2] = {{src.fd(), POLLIN, 0}, {signals.fd(), POLLIN, 0}};
    if (::poll(p, 2, timeout) < 0 && errno != EINTR) return LiveEnd::signalled;
    if (p[1].revents & POLLIN) {
      signalfd_siginfo info{};  // taken, or unblocking it on return would kill us
      if (::read(signals.fd(), &info, sizeof info) < 0) {}
      return LiveEnd::signalled;
    }
    if (p[0].revents) {
      frames.clear();
      src.read(frames);
      for (const TouchFrame& f : frames) each(f);
    }
    // The device went: its touches were ended (cancelled) by the source.
    if (!src.connected() && (had_device || dynamic_cast<EvdevSource*>(&src))) return LiveEnd::removed;
  }
}

}  // namespace fandeck
