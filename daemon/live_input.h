// A live touchscreen read from the command line (`fandeck frames --device`
// or `--seat`, `fandeck record`): the source the arguments name, read until
// --seconds pass, SIGINT or SIGTERM arrives, or the device goes away.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "daemon/touch_source.h"

namespace fandeck {

struct LiveArgs {
  std::string device;   // an evdev node, read through libevdev
  std::string seat;     // a udev seat, read through libinput
  double seconds = 0;   // 0: until a signal or removal
  std::string surface;  // --surface-mm WxH
};

// How a live read ended.
enum class LiveEnd { time_up, signalled, removed, stopped };

// EvdevSource for --device, LibinputSource for --seat. Throws InputError
// (a bad node, a bad --surface-mm) or std::runtime_error (no libinput).
std::unique_ptr<TouchSource> open_live(const LiveArgs& a);

// Reads `src`, calling `each` for every frame, until the end. `ready` is
// called once `src` has a device (a seat may start without one); returning
// true stops there.
LiveEnd read_live(TouchSource& src, double seconds, const std::function<void(const TouchFrame&)>& each,
                  const std::function<bool()>& ready = {});

}  // namespace fandeck
