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

void LibinputSource::UdevUnref::operator()(udev* u) const { udev_unref(u); }
void LibinputSource::LibinputUnref::operator()(libinput* l) const { libinput_unref(l); }

namespace {
// libinput knows no size for a device without a resolution: the nominal
// surface of MtDecoder (24", 16:9), unless the caller knows better.
SurfaceSize or_nominal(SurfaceSize s) { return s.width_mm > 0 && s.height_mm > 0 ? s : SurfaceSize{531.3, 298.9}; }
}  // namespace

LibinputSource::LibinputSource(const std::string& seat, SurfaceSize fallback_mm)
    : seat_(seat), fallback_mm_(or_nominal(fallback_mm)) {
  udev_.reset(udev_new());
  if (!udev_) throw std::runtime_error("udev_new failed");
  li_.reset(libinput_udev_create_context(&interface, nullptr, udev_.get()));
  if (!li_) throw std::runtime_error("libinput_udev_create_context failed");
  quiet(li_.get());
  if (libinput_udev_assign_seat(li_.get(), seat.c_str()) != 0)
    throw std::runtime_error("libinput cannot assign seat " + seat + " (is udev running?)");
  surface_ = fallback_mm_;
}

LibinputSource::LibinputSource(const std::vector<std::string>& nodes, SurfaceSize fallback_mm)
    : seat_("path"), fallback_mm_(or_nominal(fallback_mm)) {
  li_.reset(libinput_path_create_context(&interface, nullptr));
  if (!li_) throw std::runtime_error("libinput_path_create_context failed");
  quiet(li_.get());
  for (const std::string& n : nodes)
    if (!libinput_path_add_device(li_.get(), n.c_str()))
      throw std::runtime_error(n + ": libinput cannot open the device");
  surface_ = fallback_mm_;
}

LibinputSource::~LibinputSource() = default;

int LibinputSource::fd() const { return libinput_get_fd(li_.get()); }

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

void LibinputSource::end_touches(libinput_device* device, std::int32_t seat_slot, bool cancelled) {
  for (auto it = touches_.begin(); it != touches_.end();) {
    const bool hit = seat_slot >= 0 ? it->first == seat_slot : it->second.device == device;
    if (!hit) {
      ++it;
      continue;
    }
    Contact c = it->second.contact;
    c.state = ContactState::up;
    c.cancelled = cancelled;
    ended_.push_back(c);
    it = touches_.erase(it);
  }
}

void LibinputSource::read(std::vector<TouchFrame>& out) {
  libinput_dispatch(li_.get());
  while (libinput_event* ev = libinput_get_event(li_.get())) {
    libinput_device* dev = libinput_event_get_device(ev);
    const auto type = libinput_event_get_type(ev);
    auto* te = libinput_event_get_touch_event(ev);  // null for non-touch events
    if (te) last_t_us_ = static_cast<std::int64_t>(libinput_event_touch_get_time_usec(te));
    switch (type) {
      case LIBINPUT_EVENT_DEVICE_ADDED:
        if (libinput_device_has_capability(dev, LIBINPUT_DEVICE_CAP_TOUCH)) {
          devices_[dev] = std::string(libinput_device_get_name(dev)) + " (" + node_of(dev) + ")";
          double w = 0, h = 0;
          if (!sized_ && libinput_device_get_size(dev, &w, &h) == 0) {
            surface_ = {w, h};
            sized_ = true;
          }
        }
        break;
      case LIBINPUT_EVENT_DEVICE_REMOVED:
        // Unplugged mid-touch: its touches end, cancelled, now.
        devices_.erase(dev);
        end_touches(dev, -1, true);
        if (!ended_.empty()) flush(last_t_us_, out);
        break;
      case LIBINPUT_EVENT_TOUCH_DOWN:
      case LIBINPUT_EVENT_TOUCH_MOTION: {
        const std::int32_t slot = libinput_event_touch_get_seat_slot(te);
        auto it = touches_.find(slot);
        if (type == LIBINPUT_EVENT_TOUCH_DOWN) {
          Touch t;
          t.contact.id = next_id_++;
          t.contact.state = ContactState::down;
          t.device = dev;
          it = touches_.insert_or_assign(slot, t).first;
        } else if (it == touches_.end()) {
          break;  // motion of a touch we never saw land (or cancelled): ignore
        }
        Contact& c = it->second.contact;
        c.slot = libinput_event_touch_get_slot(te);
        c.nx = std::clamp(libinput_event_touch_get_x_transformed(te, 1.0), 0.0, 1.0);
        c.ny = std::clamp(libinput_event_touch_get_y_transformed(te, 1.0), 0.0, 1.0);
        if (sized_) {  // mm from the top-left corner
          c.x_mm = libinput_event_touch_get_x(te);
          c.y_mm = libinput_event_touch_get_y(te);
        } else {       // libinput's "mm" would be device units: use the surface size
          c.x_mm = c.nx * surface_.width_mm;
          c.y_mm = c.ny * surface_.height_mm;
        }
        // libinput does not expose device units; these are 1/65536ths of the surface.
        c.x = static_cast<std::int32_t>(std::lround(c.nx * 65535));
        c.y = static_cast<std::int32_t>(std::lround(c.ny * 65535));
        break;
      }
      case LIBINPUT_EVENT_TOUCH_UP:
        end_touches(dev, libinput_event_touch_get_seat_slot(te), false);
        break;
      case LIBINPUT_EVENT_TOUCH_CANCEL: {
        // One touch (a palm, say) or, without a slot, all of the device's.
        const std::int32_t slot = libinput_event_touch_get_seat_slot(te);
        end_touches(dev, slot, true);
        break;
      }
      case LIBINPUT_EVENT_TOUCH_FRAME:
        flush(last_t_us_, out);
        break;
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
