#include "tests/umock/mock_touchscreen.h"

#include <fcntl.h>
#include <linux/input.h>
#include <pty.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <time.h>
#include <umockdev.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fandeck::umock {

namespace {

UMockdevTestbed* testbed() {
  static UMockdevTestbed* tb = umockdev_testbed_new();  // lives as long as the process
  return tb;
}

std::string root_dir() {
  gchar* r = umockdev_testbed_get_root_dir(testbed());
  std::string s = r;
  g_free(r);
  return s;
}

std::int64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

// The worker thread's view of one evdev ioctl: resolve the caller's buffer,
// answer from the live state, complete.
gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
  auto* mock = static_cast<MockTouchscreen*>(self);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  if (request == EVIOCGRAB) {
    long value = 0;
    std::memcpy(&value, arg->data, std::min<std::size_t>(sizeof value, static_cast<std::size_t>(arg->data_len)));
    mock->state().set_grabbed(value != 0);
    umockdev_ioctl_client_complete(client, 0, 0);
    return TRUE;
  }
  const std::size_t size = EvdevState::arg_size(request);
  UMockdevIoctlData* buf = nullptr;
  if (size > 0) {
    GError* error = nullptr;
    buf = umockdev_ioctl_data_resolve(arg, 0, size, &error);
    if (error) g_error_free(error);
  }
  bool handled = false;
  static std::uint8_t none[8];
  const long rc = mock->state().answer(request, buf ? buf->data : none, buf ? size : 0, handled);
  if (buf) g_object_unref(buf);
  if (!handled) return FALSE;  // not evdev's: umockdev answers ENOTTY
  umockdev_ioctl_client_complete(client, rc < 0 ? -1 : rc, rc < 0 ? static_cast<int>(-rc) : 0);
  return TRUE;
}

// Reads go to the PTY as usual; doing them here tells the writer when a
// reader has taken what was written, so it never overfills the PTY (a
// 4096-byte buffer would split an input_event, which libevdev refuses).
gboolean on_read(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
  int err = 0;
  GError* error = nullptr;
  const int rc = umockdev_ioctl_client_execute(client, &err, &error);
  if (error) {
    g_error_free(error);
    umockdev_ioctl_client_complete(client, -1, EIO);
    return TRUE;
  }
  umockdev_ioctl_client_complete(client, rc, rc < 0 ? err : 0);
  if (rc > 0) static_cast<MockTouchscreen*>(self)->taken(rc);
  return TRUE;
}

}  // namespace

std::string unavailable() {
  const char* preload = std::getenv("LD_PRELOAD");
  // umockdev asks whether /sys is redirected, so only once a testbed exists.
  if (!preload || !std::strstr(preload, "libumockdev-preload") || (testbed(), !umockdev_in_mock_environment()))
    return std::getenv("FANDECK_UMOCK_UNAVAILABLE") ? std::getenv("FANDECK_UMOCK_UNAVAILABLE")
                                                     : "not running under libumockdev-preload";
  return {};
}

std::string no_udev_database() {
  const char* run = std::getenv("FANDECK_UMOCK_RUN");
  if (run && std::string(run) == "private") return {};
  return run ? run : "no private /run";
}

MockTouchscreen::MockTouchscreen(const DeviceInfo& device, int number)
    : node_("/dev/input/event" + std::to_string(number)),
      number_(number),
      state_(std::make_unique<EvdevState>(device)) {}

MockTouchscreen::~MockTouchscreen() {
  if (plugged()) unplug();
}

void MockTouchscreen::plug() {
  char pts[128] = {};
  if (openpty(&master_, &slave_, pts, nullptr, nullptr) != 0) throw std::runtime_error("openpty failed");
  // Not inherited: a child holding the master would never see the hang-up.
  fcntl(master_, F_SETFD, FD_CLOEXEC);
  fcntl(slave_, F_SETFD, FD_CLOEXEC);
  termios t{};
  tcgetattr(slave_, &t);
  cfmakeraw(&t);
  tcsetattr(slave_, TCSANOW, &t);
  struct stat st{};
  fstat(slave_, &st);
  const std::string maj = std::to_string(major(st.st_rdev)), min = std::to_string(minor(st.st_rdev));
  {
    std::lock_guard lock(mutex_);
    written_ = taken_ = 0;
  }
  base_us_ = shift_us_ = 0;  // set by the first write: events are stamped from then on
  delivered_.clear();
  state_ = std::make_unique<EvdevState>(state_->device());  // a device plugged in starts untouched
  const std::string root = root_dir();
  std::filesystem::create_directories(root + "/dev/input");
  std::filesystem::create_symlink(pts, root + node_);

  auto* handler = umockdev_ioctl_base_new();
  g_signal_connect(handler, "handle-ioctl", G_CALLBACK(on_ioctl), this);
  g_signal_connect(handler, "handle-read", G_CALLBACK(on_read), this);
  GError* error = nullptr;
  if (!umockdev_testbed_attach_ioctl(testbed(), node_.c_str(), handler, &error)) {
    std::string why = error ? error->message : "?";
    if (error) g_error_free(error);
    throw std::runtime_error("umockdev_testbed_attach_ioctl: " + why);
  }
  handler_ = handler;

  if (no_udev_database().empty()) {  // libudev's "initialised" mark, in our private /run
    std::filesystem::create_directories("/run/udev/data");
    udev_db_ = "/run/udev/data/c" + maj + ":" + min;
    std::ofstream(udev_db_) << "I:" << monotonic_us() << "\nE:ID_INPUT=1\nE:ID_INPUT_TOUCHSCREEN=1\n";
  }
  const std::string n = std::to_string(number_);
  const DeviceInfo& d = state_->device();
  gchar* parent = umockdev_testbed_add_device(testbed(), "input", ("virtual/input/input" + n).c_str(), nullptr,
                                              "name", d.name.c_str(), nullptr, "NAME", ("\"" + d.name + "\"").c_str(),
                                              nullptr);
  parent_syspath_ = parent;
  g_free(parent);
  gchar* dev = umockdev_testbed_add_device(testbed(), "input", ("event" + n).c_str(), parent_syspath_.c_str(), "dev",
                                           (maj + ":" + min).c_str(), nullptr, "DEVNAME", node_.c_str(), "MAJOR",
                                           maj.c_str(), "MINOR", min.c_str(), "ID_INPUT", "1",
                                           "ID_INPUT_TOUCHSCREEN", "1", nullptr);
  syspath_ = dev;
  g_free(dev);
}

void MockTouchscreen::unplug() {
  umockdev_testbed_uevent(testbed(), syspath_.c_str(), "remove");
  umockdev_testbed_remove_device(testbed(), syspath_.c_str());
  umockdev_testbed_uevent(testbed(), parent_syspath_.c_str(), "remove");
  umockdev_testbed_remove_device(testbed(), parent_syspath_.c_str());
  GError* error = nullptr;
  umockdev_testbed_detach_ioctl(testbed(), node_.c_str(), &error);
  if (error) g_error_free(error);
  g_object_unref(static_cast<UMockdevIoctlBase*>(handler_));
  handler_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(root_dir() + node_, ec);
  if (!udev_db_.empty()) std::filesystem::remove(udev_db_, ec);
  ::close(master_);  // the readers' node hangs up
  ::close(slave_);
  master_ = slave_ = -1;
}

void MockTouchscreen::taken(long bytes) {
  std::lock_guard lock(mutex_);
  taken_ += bytes;
  cv_.notify_all();
}

bool MockTouchscreen::wait_taken(const Pump& pump) {
  using clock = std::chrono::steady_clock;
  auto deadline = clock::now() + std::chrono::seconds(10);  // a bound on failure, not a measurement
  long last = -1;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (taken_ >= written_) return true;
      if (taken_ != last) {
        last = taken_;
        deadline = clock::now() + std::chrono::seconds(10);
      }
      if (clock::now() > deadline) return false;
      if (!pump) {
        cv_.wait_for(lock, std::chrono::milliseconds(100));
        continue;
      }
    }
    pump();
  }
}

bool MockTouchscreen::write_frame(const std::vector<RawEvent>& frame, const Pump& pump) {
  const std::int64_t first_t = frame.empty() ? 0 : frame.front().t_us;
  if (base_us_ == 0) base_us_ = monotonic_us() + lead_us_ - first_t;
  // Behind: half a second ahead from here on (see lead()).
  constexpr std::int64_t ahead_us = 500'000;
  if (const std::int64_t now = monotonic_us(); lead_us_ > 0 && base_us_ + shift_us_ + first_t < now + ahead_us)
    shift_us_ = now + ahead_us - base_us_ - first_t;
  std::vector<input_event> buf;
  for (const RawEvent& e : frame) {
    input_event ev{};
    const std::int64_t t = base_us_ + shift_us_ + e.t_us;
    delivered_.push_back(RawEvent{e.t_us + shift_us_, e.type, e.code, e.value});
    ev.input_event_sec = static_cast<decltype(ev.input_event_sec)>(t / 1'000'000);
    ev.input_event_usec = static_cast<decltype(ev.input_event_usec)>(t % 1'000'000);
    ev.type = e.type;
    ev.code = e.code;
    ev.value = e.value;
    buf.push_back(ev);
    state_->apply(e);
  }
  const std::size_t bytes = buf.size() * sizeof(input_event);
  {
    std::lock_guard lock(mutex_);
    written_ += static_cast<long>(bytes);
  }
  if (::write(master_, buf.data(), bytes) != static_cast<ssize_t>(bytes)) return false;
  return wait_taken(pump);
}

bool MockTouchscreen::play(const std::vector<RawEvent>& events, const Pump& pump) {
  std::vector<RawEvent> frame;
  for (const RawEvent& e : events) {
    frame.push_back(e);
    if (e.type == EV_SYN && e.code == SYN_REPORT) {
      if (!write_frame(frame, pump)) return false;
      frame.clear();
    }
  }
  return frame.empty() || write_frame(frame, pump);
}

bool MockTouchscreen::drop(const std::vector<RawEvent>& lost, const Pump& pump) {
  for (const RawEvent& e : lost) state_->apply(e);
  const std::int64_t t = lost.empty() ? 0 : lost.back().t_us;
  return write_frame({RawEvent{t, EV_SYN, SYN_DROPPED, 0}}, pump);
}

}  // namespace fandeck::umock
