// Protocol A (anonymous contacts separated by SYN_MT_REPORT) turned into
// protocol B (slots and tracking ids) by Debian's libmtdev, which matches
// contacts from frame to frame by nearest neighbour.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "daemon/input_device.h"
#include "daemon/recording.h"

struct mtdev;

namespace fandeck {

class ProtocolA {
 public:
  static constexpr int slots = 32;  // all mtdev tracks (DIM_FINGER); a big table reports 20 to 40

  explicit ProtocolA(const DeviceInfo& device);
  ~ProtocolA();
  ProtocolA(const ProtocolA&) = delete;
  ProtocolA& operator=(const ProtocolA&) = delete;

  // Puts one protocol-A event in; appends the protocol-B events it completes.
  void put(const RawEvent& ev, std::vector<RawEvent>& out);

  // The device as protocol B: ABS_MT_SLOT and ABS_MT_TRACKING_ID added.
  static DeviceInfo slotted(const DeviceInfo& device);

 private:
  std::unique_ptr<::mtdev, void (*)(::mtdev*)> mtdev_;
  std::int64_t last_t_us_ = INT64_MIN;
};

// A protocol-A recording rewritten as protocol B (for `convert --slots`).
Recording to_protocol_b(const Recording& rec);

}  // namespace fandeck
