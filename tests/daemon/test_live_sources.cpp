// Live sources against the file reader: a virtual touchscreen made with
// libevdev_uinput replays a recording; EvdevSource and LibinputSource must
// decode the same touches as MtDecoder on the file. Needs /dev/uinput.
#include <fcntl.h>
#include <libevdev/libevdev-uinput.h>
#include <libevdev/libevdev.h>
#include <poll.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "trace_util.h"

using namespace fandeck;

namespace {

bool uinput_usable() {
  int fd = ::open("/dev/uinput", O_RDWR | O_CLOEXEC);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

// Positions and states per contact, in order: what a live source must match
// (kernel timestamps are the replay's, not the recording's).
std::vector<std::tuple<int, ContactState, int, int>> touches(const std::vector<TouchFrame>& frames) {
  std::vector<std::tuple<int, ContactState, int, int>> out;
  for (auto& f : frames)
    for (auto& c : f.contacts) out.emplace_back(c.slot, c.state, c.x, c.y);
  return out;
}

std::vector<TouchFrame> drain(TouchSource& src, int ms) {
  std::vector<TouchFrame> out;
  pollfd p{src.fd(), POLLIN, 0};
  while (::poll(&p, 1, ms) > 0) src.read(out);
  return out;
}

}  // namespace

TEST_CASE("live sources decode a replayed recording like the file reader") {
  if (!uinput_usable()) {
    std::cout << "SKIP: /dev/uinput is not available here; live sources not exercised\n";
    return;
  }
  Recording rec = read_recording(test::trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu"));
  libevdev* dev = libevdev_new();
  libevdev_set_name(dev, "fandeck test touchscreen");
  libevdev_set_id_bustype(dev, BUS_VIRTUAL);
  for (int p : rec.device.properties) libevdev_enable_property(dev, static_cast<unsigned>(p));
  for (auto& [type, codes] : rec.device.codes)
    for (int code : codes) {
      if (type == EV_ABS) {
        const AbsAxis& a = rec.device.abs.at(code);
        input_absinfo info{a.value, a.minimum, a.maximum, a.fuzz, a.flat, a.resolution};
        libevdev_enable_event_code(dev, EV_ABS, static_cast<unsigned>(code), &info);
      } else {
        libevdev_enable_event_code(dev, static_cast<unsigned>(type), static_cast<unsigned>(code), nullptr);
      }
    }
  libevdev_uinput* ui = nullptr;
  REQUIRE(libevdev_uinput_create_from_device(dev, LIBEVDEV_UINPUT_OPEN_MANAGED, &ui) == 0);
  std::string node = libevdev_uinput_get_devnode(ui);
  usleep(200000);  // let udev and the kernel settle the new node
  EvdevSource evdev(node);
  LibinputSource li(std::vector<std::string>{node});
  drain(li, 100);  // DEVICE_ADDED
  for (const RawEvent& e : rec.events) libevdev_uinput_write_event(ui, e.type, e.code, e.value);
  auto want = touches(decode_all(rec.device, rec.events));
  CHECK(touches(drain(evdev, 300)) == want);
  // libinput has no device units: compare slots, states and positions
  // normalised (to the pixel of an 800x480 screen).
  auto norm = [](const std::vector<TouchFrame>& frames) {
    std::vector<std::tuple<int, ContactState, long, long>> out;
    for (auto& f : frames)
      for (auto& c : f.contacts) out.emplace_back(c.slot, c.state, std::lround(c.nx * 799), std::lround(c.ny * 479));
    return out;
  };
  CHECK(norm(drain(li, 300)) == norm(decode_all(rec.device, rec.events)));
  libevdev_uinput_destroy(ui);
  libevdev_free(dev);
}
