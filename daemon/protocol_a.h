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
  // Contacts per frame passed to libmtdev (more than libinput's 10); the
  // rest of a frame's contacts are dropped. libmtdev 1.1.6 does not bound
  // its own tables: a 32nd contact sets bit 31 of its slot mask, where its
  // foreach_bit shifts by 32 and loops for ever; more than 32 slots in use
  // index its state at -1. New slots go to the lowest free index, so with
  // at most `max_contacts` contacts a frame no slot reaches max_contacts.
  // Where the device sends its own tracking ids, last frame's and this
  // frame's contacts may all hold slots at once: half as many then.
  static constexpr int max_contacts = 24;
  static constexpr int slots = max_contacts;
  // Events a frame, for libmtdev's 512-entry queues (which wrap silently):
  // at most this many non-MT events (a touchscreen sends a handful), and
  // at most max_frame_events in all; what comes after is dropped.
  static constexpr int max_passed_events = 64;
  static constexpr int max_frame_events = 511;

  explicit ProtocolA(const DeviceInfo& device);
  ~ProtocolA();
  ProtocolA(const ProtocolA&) = delete;
  ProtocolA& operator=(const ProtocolA&) = delete;

  // Puts one protocol-A event in; appends the protocol-B events it completes.
  void put(const RawEvent& ev, std::vector<RawEvent>& out);

  // The device as protocol B: ABS_MT_SLOT and ABS_MT_TRACKING_ID added.
  static DeviceInfo slotted(const DeviceInfo& device);

  // Events dropped by the bounds above, since construction.
  std::size_t dropped_events() const { return dropped_events_; }

 private:
  std::unique_ptr<::mtdev, void (*)(::mtdev*)> mtdev_;
  bool admit(const RawEvent& ev);

  std::int64_t last_t_us_ = INT64_MIN;
  int contact_cap_ = max_contacts;
  int frame_contacts_ = 0, frame_passed_ = 0, frame_events_ = 0;  // in the frame being received
  std::size_t dropped_events_ = 0;
};

// A protocol-A recording rewritten as protocol B (for `convert --slots`).
Recording to_protocol_b(const Recording& rec);

}  // namespace fandeck
