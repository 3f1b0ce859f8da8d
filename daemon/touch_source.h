// A live source of TouchFrames: something with a file descriptor to poll
// that turns what it reads into frames. Recordings give the same frames
// through MtDecoder (see recording.h), so the pipeline after this point
// cannot tell a replay from a touchscreen.
#pragma once

#include <string>
#include <vector>

#include "gestures/touch_frame.h"

namespace fandeck {

// What a touchscreen is known by: its name, its node, its udev ID_PATH (the
// port it is plugged into; empty where udev has none). [[table]] sections
// pick their touchscreen by these (daemon/touchscreen_route.h).
struct TouchscreenId {
  std::string name, node, id_path;
};

class TouchSource {
 public:
  virtual ~TouchSource() = default;
  virtual int fd() const = 0;  // poll() it for POLLIN
  // Reads whatever is ready without blocking; appends the completed frames.
  virtual void read(std::vector<TouchFrame>& out) = 0;
  virtual SurfaceSize surface() const = 0;
  // False once no touch device is there (unplugged, or none yet).
  virtual bool connected() const = 0;
  virtual std::string describe() const = 0;  // for the log
};

}  // namespace fandeck
