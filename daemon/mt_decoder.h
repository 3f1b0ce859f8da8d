// The MT decoder: raw evdev events in, one TouchFrame out per SYN_REPORT
// that carries touch data. It speaks every dialect a touchscreen uses:
//
// - protocol B (slots, ABS_MT_TRACKING_ID): ids are the tracking ids;
// - protocol A (SYN_MT_REPORT, anonymous contacts): converted to protocol B
//   by libmtdev, which tracks contacts by nearest neighbour;
// - single touch (ABS_X/ABS_Y + BTN_TOUCH): one contact in slot 0;
// - MT_TOOL_PALM contacts are listed with palm = true;
// - SYN_DROPPED: the damaged frame (from the last SYN_REPORT up to and
//   including the next one) is discarded, as libevdev does. A recording
//   cannot be asked for the device state the way libevdev asks the kernel,
//   so every contact down at the drop ends as cancelled, and a slot that
//   carries on without a new tracking id comes back as a new contact;
// - slot numbers outside the device's range (more contacts than slots) are
//   ignored until the next valid ABS_MT_SLOT;
// - a tracking id reused after its release starts a new contact; a contact
//   id is the tracking id unless another contact listed in the same frame
//   holds it, then it gets a fresh id above 2^24.
//
// Millimetres come from each axis' resolution (units/mm). Where a device
// reports resolution 0, the configured surface size is used; without one,
// square units on a nominal 24-inch (609.6 mm) diagonal, a common kiosk
// panel: thresholds stay plausible, and `--surface-mm` gives the truth.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "daemon/input_device.h"
#include "daemon/protocol_a.h"
#include "gestures/touch_frame.h"

namespace fandeck {

struct DecoderOptions {
  SurfaceSize surface_mm{};  // fallback for resolution 0; {0,0} = nominal
  std::string source;        // named in errors (a path); default: the device name
};

class MtDecoder {
 public:
  explicit MtDecoder(const DeviceInfo& device, DecoderOptions options = {});
  ~MtDecoder();
  MtDecoder(const MtDecoder&) = delete;
  MtDecoder& operator=(const MtDecoder&) = delete;

  // Feeds one event; returns the frame completed by a SYN_REPORT, if that
  // frame carries touch data and has at least one contact.
  std::optional<TouchFrame> feed(const RawEvent& ev);

  // Ends every contact as cancelled (device gone); the frame, if any was down.
  std::optional<TouchFrame> cancel_all(std::int64_t t_us);
  // A live device opened mid-touch: what its slot already holds (libevdev's
  // slot values). The contact is listed as landing in the next frame.
  void seed_slot(int slot, std::int32_t tracking_id, std::int32_t x, std::int32_t y, bool palm);
  // Forgets the events of the frame being received (libevdev dropped it).
  void discard_partial_frame() { pending_.clear(); }

  SurfaceSize surface() const { return surface_; }
  int slots() const { return static_cast<int>(slots_.size()); }
  std::size_t dropped_frames() const { return dropped_frames_; }
  std::size_t ignored_slot_events() const { return ignored_slot_events_; }
  // Candidate contact ids examined so far: the work of keeping ids unique,
  // one or two per contact however many end in one frame.
  std::size_t id_probes() const { return id_probes_; }

 private:
  struct Slot {
    bool active = false;
    bool began = false;          // landed in the current frame
    bool seen_tracking = false;  // a tracking id event ever arrived here
    bool lost = false;           // cancelled by a drop, kernel id unknown
    bool moved = false;          // position data in the current frame
    bool known_x = false, known_y = false;  // a value ever arrived (or was read)
    std::int32_t tracking_id = -1;
    std::int32_t contact_id = 0;
    std::int32_t x = 0, y = 0;
    bool palm = false;
  };
  struct Ended {
    int slot;
    Slot state;
    bool cancelled;
  };

  std::optional<TouchFrame> feed_slotted(const RawEvent& ev);
  void apply_slotted(const RawEvent& ev);
  void begin(int slot, std::int32_t tracking_id);
  void end(int slot, bool cancelled);
  std::optional<TouchFrame> emit(std::int64_t t_us);
  Contact contact(int slot, const Slot& s, ContactState state) const;
  std::int32_t assign_id(std::int32_t wanted);

  DeviceInfo device_;
  SurfaceSize surface_{};
  AbsAxis ax_{}, ay_{};
  double mm_per_x_ = 0, mm_per_y_ = 0;
  bool multitouch_ = false;
  std::unique_ptr<ProtocolA> protocol_a_;
  std::vector<RawEvent> converted_;
  std::vector<RawEvent> frame_a_;  // protocol A: the frame being received
  std::vector<Slot> slots_;
  std::vector<Ended> ended_;
  std::vector<RawEvent> pending_;  // the frame being received
  int current_slot_ = 0;
  bool dropping_ = false;
  bool touch_data_ = false;
  std::int32_t next_id_ = 1 << 24;
  std::int32_t single_touch_count_ = 0;
  std::size_t dropped_frames_ = 0;
  std::size_t ignored_slot_events_ = 0;
  std::size_t id_probes_ = 0;
  // Contact ids held by an active slot or by a contact ended in this frame,
  // with how many hold each: assign_id asks in O(1).
  std::unordered_map<std::int32_t, int> ids_in_use_;
};

// Decodes a whole event stream.
std::vector<TouchFrame> decode_all(const DeviceInfo& device, const std::vector<RawEvent>& events,
                                   DecoderOptions options = {});

}  // namespace fandeck
