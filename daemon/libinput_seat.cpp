#include "daemon/libinput_seat.h"

#include <fcntl.h>
#include <libinput.h>
#include <libudev.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace fandeck {

namespace {

int open_restricted(const char* path, int flags, void*) {
  int fd = ::open(path, flags | O_CLOEXEC);
  return fd < 0 ? -errno : fd;
}
void close_restricted(int fd, void*) { ::close(fd); }
const libinput_interface interface = {open_restricted, close_restricted};

// libinput reports nothing below warnings unless asked; keep it quiet.
void quiet(libinput* li) { libinput_log_set_priority(li, LIBINPUT_LOG_PRIORITY_ERROR); }

std::string node_of(libinput_device* d) {
  return std::string("/dev/input/") + libinput_device_get_sysname(d);
}

}  // namespace

LibinputSource::LibinputSource(const std::string& seat) : seat_(seat) {
  udev_ = udev_new();
  if (!udev_) throw std::runtime_error("udev_new failed");
  li_ = libinput_udev_create_context(&interface, nullptr, udev_);
  if (!li_) throw std::runtime_error("libinput_udev_create_context failed");
  quiet(li_);
  if (libinput_udev_assign_seat(li_, seat.c_str()) != 0)
    throw std::runtime_error("libinput cannot assign seat " + seat + " (is udev running?)");
}

LibinputSource::LibinputSource(const std::vector<std::string>& nodes) : seat_("path") {
  li_ = libinput_path_create_context(&interface, nullptr);
  if (!li_) throw std::runtime_error("libinput_path_create_context failed");
  quiet(li_);
  for (const std::string& n : nodes)
    if (!libinput_path_add_device(li_, n.c_str()))
      throw std::runtime_error(n + ": libinput cannot open the device");
}

LibinputSource::~LibinputSource() {
  if (li_) libinput_unref(li_);
  if (udev_) udev_unref(udev_);
}

int LibinputSource::fd() const { return libinput_get_fd(li_); }

std::string LibinputSource::describe() const {
  std::string s = "libinput " + seat_;
  for (auto& [d, name] : devices_) s += ", " + name;
  return s;
}

void LibinputSource::flush(std::int64_t t_us, std::vector<TouchFrame>& out) {
  TouchFrame f;
  f.t_us = t_us;
  for (auto& e : ended_) f.contacts.push_back(e);
  ended_.clear();
  for (auto& [slot, t] : touches_) {
    f.contacts.push_back(t.contact);
    t.contact.state = ContactState::move;
  }
  if (!f.contacts.empty()) out.push_back(std::move(f));
}

void LibinputSource::read(std::vector<TouchFrame>& out) {
  libinput_dispatch(li_);
  while (libinput_event* ev = libinput_get_event(li_)) {
    libinput_device* dev = libinput_event_get_device(ev);
    switch (libinput_event_get_type(ev)) {
      case LIBINPUT_EVENT_DEVICE_ADDED:
        if (libinput_device_has_capability(dev, LIBINPUT_DEVICE_CAP_TOUCH)) {
          devices_[dev] = std::string(libinput_device_get_name(dev)) + " (" + node_of(dev) + ")";
          double w = 0, h = 0;
          if (surface_.width_mm <= 0 && libinput_device_get_size(dev, &w, &h) == 0)
            surface_ = {w, h};
        }
        break;
      case LIBINPUT_EVENT_DEVICE_REMOVED: {
        devices_.erase(dev);
        std::int64_t t = 0;
        for (auto it = touches_.begin(); it != touches_.end();) {
          if (it->second.device != dev) { ++it; continue; }
          Contact c = it->second.contact;
          c.state = ContactState::up;
          c.cancelled = true;
          ended_.push_back(c);
          it = touches_.erase(it);
        }
        if (!ended_.empty()) flush(t, out);
        break;
      }
      case LIBINPUT_EVENT_TOUCH_DOWN:
      case LIBINPUT_EVENT_TOUCH_MOTION: {
        auto* te = libinput_event_get_touch_event(ev);
        std::int32_t slot = libinput_event_touch_get_seat_slot(te);
        bool down = libinput_event_get_type(ev) == LIBINPUT_EVENT_TOUCH_DOWN;
        Touch& t = touches_[slot];
        if (down) {
          t = Touch{};
          t.contact.id = next_id_++;
          t.contact.state = ContactState::down;
          t.device = dev;
        }
        t.contact.slot = libinput_event_touch_get_slot(te);
        t.contact.nx = std::clamp(libinput_event_touch_get_x_transformed(te, 1.0), 0.0, 1.0);
        t.contact.ny = std::clamp(libinput_event_touch_get_y_transformed(te, 1.0), 0.0, 1.0);
        t.contact.x_mm = libinput_event_touch_get_x(te);  // mm from the top-left corner
        t.contact.y_mm = libinput_event_touch_get_y(te);
        // libinput does not expose device units; these are 1/65536ths of the surface.
        t.contact.x = static_cast<std::int32_t>(std::lround(t.contact.nx * 65535));
        t.contact.y = static_cast<std::int32_t>(std::lround(t.contact.ny * 65535));
        break;
      }
      case LIBINPUT_EVENT_TOUCH_UP:
      case LIBINPUT_EVENT_TOUCH_CANCEL: {
        auto* te = libinput_event_get_touch_event(ev);
        bool cancel = libinput_event_get_type(ev) == LIBINPUT_EVENT_TOUCH_CANCEL;
        std::int32_t slot = libinput_event_touch_get_seat_slot(te);
        // A cancel carries no slot: it ends every touch of the device.
        for (auto it = touches_.begin(); it != touches_.end();) {
          bool hit = cancel ? it->second.device == dev : it->first == slot;
          if (!hit) { ++it; continue; }
          Contact c = it->second.contact;
          c.state = ContactState::up;
          c.cancelled = cancel;
          ended_.push_back(c);
          it = touches_.erase(it);
        }
        if (cancel) flush(static_cast<std::int64_t>(libinput_event_touch_get_time_usec(te)), out);
        break;
      }
      case LIBINPUT_EVENT_TOUCH_FRAME: {
        auto* te = libinput_event_get_touch_event(ev);
        flush(static_cast<std::int64_t>(libinput_event_touch_get_time_usec(te)), out);
        break;
      }
      default:
        break;
    }
    libinput_event_destroy(ev);
  }
}

int list_touch_devices(std::ostream& out, std::ostream& err) {
  udev* u = udev_new();
  libinput* li = u ? libinput_udev_create_context(&interface, nullptr, u) : nullptr;
  if (!li || libinput_udev_assign_seat(li, "seat0") != 0) {
    err << "fandeck devices: libinput cannot open seat0 (is udev running? are you in group input?)\n";
    if (li) libinput_unref(li);
    if (u) udev_unref(u);
    return 1;
  }
  quiet(li);
  libinput_dispatch(li);
  int found = 0;
  while (libinput_event* ev = libinput_get_event(li)) {
    libinput_device* d = libinput_event_get_device(ev);
    if (libinput_event_get_type(ev) == LIBINPUT_EVENT_DEVICE_ADDED &&
        libinput_device_has_capability(d, LIBINPUT_DEVICE_CAP_TOUCH)) {
      nlohmann::ordered_json j;
      j["name"] = libinput_device_get_name(d);
      j["node"] = node_of(d);
      double w = 0, h = 0;
      if (libinput_device_get_size(d, &w, &h) == 0)
        j["size_mm"] = {w, h};
      else
        j["size_mm"] = nullptr;  // the device reports no resolution
      j["slots"] = libinput_device_touch_get_touch_count(d);
      out << j.dump() << '\n';
      ++found;
    }
    libinput_event_destroy(ev);
  }
  if (!found) err << "fandeck devices: no touch device on seat0\n";
  libinput_unref(li);
  udev_unref(u);
  return 0;
}

}  // namespace fandeck
