// Touch input through libinput on a udev seat (the kiosk's normal source),
// or on explicit device nodes (libinput's path backend: tests, and setups
// without udev). Devices may come and go at run time; TOUCH_CANCEL ends the
// touches as cancelled, and so does unplugging (libinput lifts a removed
// device's touches as ordinary ups, which would read as taps or flicks).
//
// Positions are in device units and millimetres exactly as MtDecoder gives
// them for the same device: libinput scales over max - min + 1 units, the
// decoder over max - min, so the axis ranges are read from the fd libinput
// opened (through our open_restricted) and libinput's scale undone.
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "daemon/input_device.h"
#include "daemon/touch_source.h"

struct libinput;
struct libinput_device;
struct libinput_event;
struct libinput_event_touch;
struct udev;

namespace fandeck {

class LibinputSource : public TouchSource {
 public:
  // Seat backend (udev); throws std::runtime_error if libinput cannot start.
  explicit LibinputSource(const std::string& seat = "seat0", SurfaceSize fallback_mm = {});
  // Path backend on the given nodes.
  explicit LibinputSource(const std::vector<std::string>& nodes, SurfaceSize fallback_mm = {});
  ~LibinputSource() override;

  int fd() const override;
  void read(std::vector<TouchFrame>& out) override;
  SurfaceSize surface() const override { return surface_; }
  bool connected() const override { return !devices_.empty(); }
  std::string describe() const override;
  std::vector<std::string> nodes() const;  // the touch devices' nodes
  // Which touchscreens this source reads (one table's, when there are
  // several): asked once per device as it appears; unset: every one.
  std::function<bool(const TouchscreenId&)> accept;

  // For open_restricted/close_restricted: the fds libinput holds, by path.
  void opened(const char* path, int fd) { fds_[path] = fd; }
  void closed(int fd);

 private:
  struct Touch {
    Contact contact;
    ::libinput_device* device = nullptr;
  };
  struct Device {
    std::string name, node;
    bool units = false;     // x/y axes known: positions in device units
    AbsAxis x{}, y{};
    double mm_per_x = 0, mm_per_y = 0;
  };
  void add_device(::libinput_device* dev);
  void handle(::libinput_event* ev, bool removing, std::vector<TouchFrame>& out);
  void place(Contact& c, const Device& d, ::libinput_event_touch* te) const;
  void flush(std::int64_t t_us, std::vector<TouchFrame>& out);
  void end_touches(::libinput_device* device, std::int32_t seat_slot, bool cancelled);

  struct UdevUnref { void operator()(::udev* u) const; };
  struct LibinputUnref { void operator()(::libinput* l) const; };
  std::unique_ptr<::udev, UdevUnref> udev_;        // released even when a constructor throws
  std::unique_ptr<::libinput, LibinputUnref> li_;
  std::string seat_;
  std::map<::libinput_device*, Device> devices_;       // touch devices present
  std::set<::libinput_device*> ignored_;               // touch devices another source reads
  std::map<std::string, int> fds_;                     // opened by libinput, by path
  std::map<std::int32_t, Touch> touches_;               // by seat slot
  std::vector<Contact> ended_;
  SurfaceSize surface_{};
  SurfaceSize fallback_mm_{};   // for devices without a resolution (libinput has no size)
  bool sized_ = false;          // surface_ came from the first touch device
  std::int64_t last_t_us_ = 0;
  std::int32_t next_id_ = 0;
};

// The identity of a device libinput reports (name, node, udev ID_PATH).
TouchscreenId identify(::libinput_device* device);

// `fandeck devices`: name, node, ID_PATH, size in mm, slots and, given
// `table_for`, the table of each touch device (-1: none, printed as null).
int list_touch_devices(std::ostream& out, std::ostream& err,
                       const std::function<int(const TouchscreenId&)>& table_for = {});

}  // namespace fandeck
