#include "daemon/evdev_source.h"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <poll.h>
#include <unistd.h>

#include <time.h>

#include <cerrno>
#include <cstring>

namespace fandeck {

namespace {
// A removed evdev node polls POLLHUP | POLLERR (and a hung-up tty, as a
// mocked one is, reads 0 bytes rather than failing with ENODEV).
bool hung_up(int fd) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL));
}
}  // namespace

DeviceInfo describe(const ::libevdev* dev) {
  DeviceInfo d;
  d.name = libevdev_get_name(dev) ? libevdev_get_name(dev) : "";
  d.bustype = static_cast<std::uint16_t>(libevdev_get_id_bustype(dev));
  d.vendor = static_cast<std::uint16_t>(libevdev_get_id_vendor(dev));
  d.product = static_cast<std::uint16_t>(libevdev_get_id_product(dev));
  d.version = static_cast<std::uint16_t>(libevdev_get_id_version(dev));
  for (unsigned p = 0; p <= INPUT_PROP_MAX; ++p)
    if (libevdev_has_property(dev, p)) d.properties.insert(static_cast<int>(p));
  for (unsigned type = 0; type <= EV_MAX; ++type) {
    if (!libevdev_has_event_type(dev, type)) continue;
    int max = libevdev_event_type_get_max(type);
    auto& set = d.codes[static_cast<int>(type)];
    for (int code = 0; code <= max; ++code)
      if (libevdev_has_event_code(dev, type, static_cast<unsigned>(code))) set.insert(code);
  }
  for (int code : d.codes[EV_ABS]) {
    const input_absinfo* a = libevdev_get_abs_info(dev, static_cast<unsigned>(code));
    if (a) d.abs[code] = AbsAxis{a->value, a->minimum, a->maximum, a->fuzz, a->flat, a->resolution};
  }
  return d;
}

EvdevSource::EvdevSource(const std::string& node, DecoderOptions options) : node_(node) {
  fd_ = ::open(node.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw InputError(node, std::string("cannot open: ") + std::strerror(errno));
  int rc = libevdev_new_from_fd(fd_, &dev_);
  if (rc < 0) {
    ::close(fd_);
    throw InputError(node, std::string("not an evdev device: ") + std::strerror(-rc));
  }
  // Event times from the monotonic clock, like libinput's: the daemon
  // steps the fan to CLOCK_MONOTONIC.
  libevdev_set_clock_id(dev_, CLOCK_MONOTONIC);
  device_ = fandeck::describe(dev_);
  try {
    decoder_ = std::make_unique<MtDecoder>(device_, options);
    // Fingers already down when we opened the node: the kernel will not
    // repeat their values, so take them from libevdev's slot state.
    for (int slot = 0; slot < libevdev_get_num_slots(dev_); ++slot) {
      const int tid = libevdev_get_slot_value(dev_, static_cast<unsigned>(slot), ABS_MT_TRACKING_ID);
      if (tid < 0) continue;
      decoder_->seed_slot(slot, tid, libevdev_get_slot_value(dev_, static_cast<unsigned>(slot), ABS_MT_POSITION_X),
                          libevdev_get_slot_value(dev_, static_cast<unsigned>(slot), ABS_MT_POSITION_Y),
                          libevdev_get_slot_value(dev_, static_cast<unsigned>(slot), ABS_MT_TOOL_TYPE) == MT_TOOL_PALM);
    }
  } catch (...) {
    libevdev_free(dev_);
    ::close(fd_);
    throw;
  }
}

EvdevSource::~EvdevSource() {
  libevdev_free(dev_);
  if (fd_ >= 0) ::close(fd_);
}

std::string EvdevSource::describe() const { return node_ + " (" + device_.name + ")"; }

void EvdevSource::read(std::vector<TouchFrame>& out) {
  if (!connected_) return;
  unsigned flag = LIBEVDEV_READ_FLAG_NORMAL;
  for (;;) {
    input_event ev{};
    int rc = libevdev_next_event(dev_, flag, &ev);
    if (rc == -EAGAIN) {
      if (flag == LIBEVDEV_READ_FLAG_SYNC) {  // sync done: back to normal reading
        flag = LIBEVDEV_READ_FLAG_NORMAL;
        continue;
      }
      if (!hung_up(fd_)) return;
      rc = -ENODEV;
    }
    if (rc < 0) {  // -ENODEV: unplugged. End every touch rather than leave it stuck.
      connected_ = false;
      if (auto f = decoder_->cancel_all(last_t_us_)) out.push_back(std::move(*f));
      return;
    }
    RawEvent e{static_cast<std::int64_t>(ev.input_event_sec) * 1'000'000 + ev.input_event_usec,
               ev.type, ev.code, ev.value};
    last_t_us_ = e.t_us;
    if (rc == LIBEVDEV_READ_STATUS_SYNC) {
      // The first SYNC event is the SYN_DROPPED itself; libevdev has already
      // thrown away the damaged frame. The rest is the true state.
      flag = LIBEVDEV_READ_FLAG_SYNC;
      if (e.type == EV_SYN && e.code == SYN_DROPPED) {
        decoder_->discard_partial_frame();
        continue;
      }
    }
    if (on_event) on_event(e);
    if (auto f = decoder_->feed(e)) out.push_back(std::move(*f));
  }
}

}  // namespace fandeck
