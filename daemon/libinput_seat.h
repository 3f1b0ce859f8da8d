// Touch input through libinput on a udev seat (the kiosk's normal source),
// or on explicit device nodes (libinput's path backend: tests, and setups
// without udev). Devices may come and go at run time; TOUCH_CANCEL ends the
// touches as cancelled.
#pragma once

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "daemon/touch_source.h"

struct libinput;
struct libinput_device;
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

 private:
  struct Touch {
    Contact contact;
    ::libinput_device* device = nullptr;
    bool changed = false;
  };
  void flush(std::int64_t t_us, std::vector<TouchFrame>& out);
  void end_touches(::libinput_device* device, std::int32_t seat_slot, bool cancelled);

  struct UdevUnref { void operator()(::udev* u) const; };
  struct LibinputUnref { void operator()(::libinput* l) const; };
  std::unique_ptr<::udev, UdevUnref> udev_;        // released even when a constructor throws
  std::unique_ptr<::libinput, LibinputUnref> li_;
  std::string seat_;
  std::map<::libinput_device*, std::string> devices_;  // touch devices present
  std::map<std::int32_t, Touch> touches_;               // by seat slot
  std::vector<Contact> ended_;
  SurfaceSize surface_{};
  SurfaceSize fallback_mm_{};   // for devices without a resolution (libinput has no size)
  bool sized_ = false;          // surface_ came from libinput_device_get_size
  std::int64_t last_t_us_ = 0;
  std::int32_t next_id_ = 0;
};

// `fandeck devices`: name, node, size in mm and slots of each touch device.
int list_touch_devices(std::ostream& out, std::ostream& err);

}  // namespace fandeck
