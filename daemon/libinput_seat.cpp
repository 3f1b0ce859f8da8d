#include "daemon/libinput_seat.h"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <libinput.h>
#include <libudev.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <ostream>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "daemon/evdev_source.h"
#include "daemon/mt_decoder.h"

namespace fandeck {

namespace {

int open_restricted(const char* path, int flags, void* user) {
  int fd = ::open(path, flags | O_CLOEXEC);
  if (fd < 0) return -errno;
  if (user) static_cast<LibinputSource*>(user)->opened(path, fd);
  return fd;
}
void close_restricted(int fd, void* user) {
  if (user) static_cast<LibinputSource*>(user)->closed(fd);
  ::close(fd);
}
const libinput_interface interface = {open_restricted, close_restricted};

// libinput reports nothing below warnings unless asked; keep it quiet.
void quiet(libinput* li) { libinput_log_set_priority(li, LIBINPUT_LOG_PRIORITY_ERROR); }

std::string node_of(libinput_device* d) {
  return std::string("/dev/input/") + libinput_device_get_sysname(d);
}

bool is_touch_event(libinput_event_type t) {
  return t == LIBINPUT_EVENT_TOUCH_DOWN || t == LIBINPUT_EVENT_TOUCH_UP || t == LIBINPUT_EVENT_TOUCH_MOTION ||
         t == LIBINPUT_EVENT_TOUCH_CANCEL || t == LIBINPUT_EVENT_TOUCH_FRAME;
}

// libinput knows no size for a device without a resolution: the nominal
// surface of MtDecoder (24", 16:9), unless the caller knows better.
SurfaceSize or_nominal(SurfaceSize s) { return s.width_mm > 0 && s.height_mm > 0 ? s : SurfaceSize{531.3, 298.9}; }

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

TouchscreenId identify(libinput_device* d) {
  TouchscreenId id;
  id.name = libinput_device_get_name(d);
  id.node = node_of(d);
  if (udev_device* u = libinput_device_get_udev_device(d)) {
    if (const char* n = udev_device_get_devnode(u)) id.node = n;
    if (const char* p = udev_device_get_property_value(u, "ID_PATH")) id.id_path = p;
    udev_device_unref(u);
  }
  return id;
}

void LibinputSource::UdevUnref::operator()(udev* u) const { udev_unref(u); }
void LibinputSource::LibinputUnref::operator()(libinput* l) const { libinput_unref(l); }

LibinputSource::LibinputSource(const std::string& seat, SurfaceSize fallback_mm)
    : seat_(seat), fallback_mm_(fallback_mm) {
  udev_.reset(udev_new());
  if (!udev_) throw std::runtime_error("udev_new failed");
  li_.reset(libinput_udev_create_context(&interface, this, udev_.get()));
  if (!li_) throw std::runtime_error("libinput_udev_create_context failed");
  quiet(li_.get());
  if (libinput_udev_assign_seat(li_.get(), seat.c_str()) != 0)
    throw std::runtime_error("libinput cannot assign seat " + seat + " (is udev running?)");
  surface_ = or_nominal(fallback_mm_);
}

LibinputSource::LibinputSource(const std::vector<std::string>& nodes, SurfaceSize fallback_mm)
    : seat_("path"), fallback_mm_(fallback_mm) {
  li_.reset(libinput_path_create_context(&interface, this));
  if (!li_) throw std::runtime_error("libinput_path_create_context failed");
  quiet(li_.get());
  for (const std::string& n : nodes)
    if (!libinput_path_add_device(li_.get(), n.c_str()))
      throw std::runtime_error(n + ": libinput cannot open the device");
  surface_ = or_nominal(fallback_mm_);
}

// The context goes first: it closes its devices through close_restricted.
LibinputSource::~LibinputSource() { li_.reset(); }

int LibinputSource::fd() const { return libinput_get_fd(li_.get()); }

void LibinputSource::closed(int fd) {
  for (auto it = fds_.begin(); it != fds_.end(); ++it)
    if (it->second == fd) {
      fds_.erase(it);
      return;
    }
}

std::string LibinputSource::describe() const {
  std::string s = "libinput " + seat_;
  for (auto& [d, device] : devices_) s += ", " + device.name;
  return s;
}

std::vector<std::string> LibinputSource::nodes() const {
  std::vector<std::string> out;
  for (auto& [d, device] : devices_) out.push_back(device.node);
  return out;
}

void LibinputSource::add_device(libinput_device* dev) {
  Device d;
  d.name = std::string(libinput_device_get_name(dev)) + " (" + node_of(dev) + ")";
  // The axes, from the fd libinput opened: its udev node's, else the only one.
  udev_device* u = libinput_device_get_udev_device(dev);
  const char* devnode = u ? udev_device_get_devnode(u) : nullptr;
  d.node = devnode ? devnode : node_of(dev);
  auto it = devnode ? fds_.find(devnode) : fds_.end();
  if (it == fds_.end() && fds_.size() == 1) it = fds_.begin();
  ::libevdev* evdev = nullptr;
  if (it != fds_.end() && libevdev_new_from_fd(it->second, &evdev) == 0) {
    try {
      const DeviceInfo info = fandeck::describe(evdev);
      const MtDecoder decoder(info, DecoderOptions{fallback_mm_, {}});  // owns units -> mm
      const bool mt = info.is_multitouch();
      d.x = *info.axis(mt ? ABS_MT_POSITION_X : ABS_X);
      d.y = *info.axis(mt ? ABS_MT_POSITION_Y : ABS_Y);
      d.mm_per_x = decoder.surface().width_mm / std::max(1.0, double(d.x.maximum) - d.x.minimum);
      d.mm_per_y = decoder.surface().height_mm / std::max(1.0, double(d.y.maximum) - d.y.minimum);
      d.units = true;
      if (!sized_) {
        surface_ = decoder.surface();
        sized_ = true;
      }
    } catch (const InputError&) {
      // not a touch device by the decoder's rules: libinput's scale below
    }
    libevdev_free(evdev);
  }
  if (u) udev_device_unref(u);
  double w = 0, h = 0;
  if (!sized_ && libinput_device_get_size(dev, &w, &h) == 0) {
    surface_ = {w, h};
    sized_ = true;
  }
  devices_[dev] = d;
}

void LibinputSource::place(Contact& c, const Device& d, libinput_event_touch* te) const {
  if (d.units) {  // undo libinput's scale over (max - min + 1) units
    const double ux = libinput_event_touch_get_x_transformed(te, double(d.x.maximum) - d.x.minimum + 1);
    const double uy = libinput_event_touch_get_y_transformed(te, double(d.y.maximum) - d.y.minimum + 1);
    c.x = d.x.minimum + static_cast<std::int32_t>(std::lround(ux));
    c.y = d.y.minimum + static_cast<std::int32_t>(std::lround(uy));
    const double cx = double(std::clamp(c.x, d.x.minimum, d.x.maximum)) - d.x.minimum;
    const double cy = double(std::clamp(c.y, d.y.minimum, d.y.maximum)) - d.y.minimum;
    c.x_mm = cx * d.mm_per_x;
    c.y_mm = cy * d.mm_per_y;
    c.nx = d.x.maximum > d.x.minimum ? clamp01(cx / (double(d.x.maximum) - d.x.minimum)) : 0;
    c.ny = d.y.maximum > d.y.minimum ? clamp01(cy / (double(d.y.maximum) - d.y.minimum)) : 0;
    return;
  }
  // No axes known: libinput's own scale, units are 1/65536ths of the surface.
  c.nx = clamp01(libinput_event_touch_get_x_transformed(te, 1.0));
  c.ny = clamp01(libinput_event_touch_get_y_transformed(te, 1.0));
  c.x_mm = c.nx * surface_.width_mm;
  c.y_mm = c.ny * surface_.height_mm;
  c.x = static_cast<std::int32_t>(std::lround(c.nx * 65535));
  c.y = static_cast<std::int32_t>(std::lround(c.ny * 65535));
}

void LibinputSource::flush(std::int64_t t_us, std::vector<TouchFrame>& out) {
  // In MtDecoder's order: by slot, a contact that ended before one that
  // landed in the same slot.
  std::vector<std::pair<int, Contact>> listed;
  for (auto& e : ended_) listed.emplace_back(2 * e.slot, e);
  ended_.clear();
  for (auto& [seat_slot, t] : touches_) {
    listed.emplace_back(2 * t.contact.slot + 1, t.contact);
    t.contact.state = ContactState::move;
  }
  std::stable_sort(listed.begin(), listed.end(), [](auto& a, auto& b) { return a.first < b.first; });
  TouchFrame f;
  f.t_us = t_us;
  for (auto& [key, c] : listed) f.contacts.push_back(c);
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
  std::vector<libinput_event*> batch;
  while (libinput_event* ev = libinput_get_event(li_.get())) batch.push_back(ev);
  // A device being removed has its touches lifted first, in the same
  // dispatch: those ups are cancels. Walk back to find them.
  std::vector<bool> removing(batch.size(), false);
  std::set<libinput_device*> going;
  for (std::size_t i = batch.size(); i-- > 0;) {
    libinput_device* dev = libinput_event_get_device(batch[i]);
    const auto type = libinput_event_get_type(batch[i]);
    if (type == LIBINPUT_EVENT_DEVICE_REMOVED) going.insert(dev);
    if (type == LIBINPUT_EVENT_TOUCH_DOWN || type == LIBINPUT_EVENT_TOUCH_MOTION) going.erase(dev);
    removing[i] = going.count(dev) > 0;
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    handle(batch[i], removing[i], out);
    libinput_event_destroy(batch[i]);
  }
}

void LibinputSource::handle(libinput_event* ev, bool removing, std::vector<TouchFrame>& out) {
  libinput_device* dev = libinput_event_get_device(ev);
  const auto type = libinput_event_get_type(ev);
  if (type == LIBINPUT_EVENT_DEVICE_ADDED) {
    if (!libinput_device_has_capability(dev, LIBINPUT_DEVICE_CAP_TOUCH)) return;
    if (accept && !accept(identify(dev)))
      ignored_.insert(dev);
    else
      add_device(dev);
    return;
  }
  if (ignored_.count(dev)) {  // another table's touchscreen
    if (type == LIBINPUT_EVENT_DEVICE_REMOVED) ignored_.erase(dev);
    return;
  }
  if (type == LIBINPUT_EVENT_DEVICE_REMOVED) {  // unplugged mid-touch: its touches end, cancelled, now
    devices_.erase(dev);
    end_touches(dev, -1, true);
    if (!ended_.empty()) flush(last_t_us_, out);
    return;
  }
  if (!is_touch_event(type)) return;  // get_touch_event on these is a client bug
  auto* te = libinput_event_get_touch_event(ev);
  last_t_us_ = static_cast<std::int64_t>(libinput_event_touch_get_time_usec(te));
  switch (type) {
    case LIBINPUT_EVENT_TOUCH_DOWN:
    case LIBINPUT_EVENT_TOUCH_MOTION: {
      const std::int32_t seat_slot = libinput_event_touch_get_seat_slot(te);
      auto it = touches_.find(seat_slot);
      if (type == LIBINPUT_EVENT_TOUCH_DOWN) {
        Touch t;
        t.contact.id = next_id_++;
        t.contact.state = ContactState::down;
        t.device = dev;
        it = touches_.insert_or_assign(seat_slot, t).first;
      } else if (it == touches_.end()) {
        break;  // motion of a touch we never saw land (or cancelled): ignore
      }
      Contact& c = it->second.contact;
      c.slot = std::max(0, libinput_event_touch_get_slot(te));  // -1: a single-touch device
      auto d = devices_.find(dev);
      place(c, d != devices_.end() ? d->second : Device{}, te);
      break;
    }
    case LIBINPUT_EVENT_TOUCH_UP:
      end_touches(dev, libinput_event_touch_get_seat_slot(te), removing);
      break;
    case LIBINPUT_EVENT_TOUCH_CANCEL:  // one touch (a palm, say) or, without a slot, all of the device's
      end_touches(dev, libinput_event_touch_get_seat_slot(te), true);
      break;
    case LIBINPUT_EVENT_TOUCH_FRAME:
      flush(last_t_us_, out);
      break;
    default:
      break;
  }
}

int list_touch_devices(std::ostream& out, std::ostream& err, const std::function<int(const TouchscreenId&)>& table_for) {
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
      const TouchscreenId id = identify(d);
      j["name"] = id.name;
      j["node"] = id.node;
      j["id_path"] = id.id_path.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(id.id_path);
      double w = 0, h = 0;
      if (libinput_device_get_size(d, &w, &h) == 0)
        j["size_mm"] = {w, h};
      else
        j["size_mm"] = nullptr;  // the device reports no resolution
      j["slots"] = libinput_device_touch_get_touch_count(d);
      if (table_for) {
        const int t = table_for(id);
        j["table"] = t >= 0 ? nlohmann::ordered_json(t) : nlohmann::ordered_json();  // null: no table reads it
      }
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
