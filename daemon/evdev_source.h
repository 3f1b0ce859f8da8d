// One evdev device node read through libevdev. SYN_DROPPED is resolved the
// way libevdev means it: the device's real state is read back with
// LIBEVDEV_READ_FLAG_SYNC and fed to the decoder as an ordinary frame.
#pragma once

#include <functional>
#include <memory>

#include "daemon/input_device.h"
#include "daemon/mt_decoder.h"
#include "daemon/touch_source.h"

struct libevdev;

namespace fandeck {

// The description libevdev reads from an open device.
DeviceInfo describe(const ::libevdev* dev);

class EvdevSource : public TouchSource {
 public:
  // Throws InputError when the node cannot be opened or is not a touch device.
  explicit EvdevSource(const std::string& node, DecoderOptions options = {});
  ~EvdevSource() override;

  int fd() const override { return fd_; }
  void read(std::vector<TouchFrame>& out) override;
  SurfaceSize surface() const override { return decoder_->surface(); }
  bool connected() const override { return connected_; }
  std::string describe() const override;
  const DeviceInfo& device() const { return device_; }
  // Sees every event as the decoder gets it (`fandeck record`): after a
  // SYN_DROPPED, libevdev's resync events instead of what was lost.
  std::function<void(const RawEvent&)> on_event;

 private:
  std::string node_;
  int fd_ = -1;
  ::libevdev* dev_ = nullptr;
  DeviceInfo device_;
  std::unique_ptr<MtDecoder> decoder_;
  bool connected_ = true;
  std::int64_t last_t_us_ = 0;
};

}  // namespace fandeck
