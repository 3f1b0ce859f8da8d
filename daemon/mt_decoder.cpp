#include "daemon/mt_decoder.h"

#include <linux/input.h>

#include <algorithm>
#include <cmath>

namespace fandeck {

namespace {

constexpr double nominal_diagonal_mm = 609.6;  // 24 inches
constexpr int max_slots = 256;                 // the kernel's input_mt allows far fewer
constexpr std::int32_t fresh_ids = 1 << 24;   // ids given where the tracking id is taken

bool is_touch_event(const RawEvent& ev) {
  if (ev.type == EV_ABS)
    return (ev.code >= ABS_MT_SLOT && ev.code <= ABS_MT_TOOL_Y) || ev.code == ABS_X ||
           ev.code == ABS_Y || ev.code == ABS_PRESSURE;
  if (ev.type == EV_KEY)
    return ev.code == BTN_TOUCH || (ev.code >= BTN_TOOL_PEN && ev.code <= BTN_TOOL_QUADTAP) ||
           ev.code == BTN_TOOL_QUINTTAP;
  return false;
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

MtDecoder::MtDecoder(const DeviceInfo& device, DecoderOptions options)
    : device_(device) {
  multitouch_ = device.is_multitouch();
  const AbsAxis* x = device.axis(multitouch_ ? ABS_MT_POSITION_X : ABS_X);
  const AbsAxis* y = device.axis(multitouch_ ? ABS_MT_POSITION_Y : ABS_Y);
  const std::string who = !options.source.empty() ? options.source : device.name.empty() ? "device" : device.name;
  if (device.slot_count() > max_slots)
    throw InputError(who, "absurd ABS_MT_SLOT range (" + std::to_string(device.slot_count()) + " slots)");
  if (!x || !y)
    throw InputError(!options.source.empty() ? options.source : device.name.empty() ? "device" : device.name,
                     "not a touch device: no ABS_MT_POSITION_X/Y or ABS_X/Y axes");
  ax_ = *x;
  ay_ = *y;
  // In double: a full int32 axis range does not fit an int.
  const double wu = std::max(1.0, double(ax_.maximum) - ax_.minimum), hu = std::max(1.0, double(ay_.maximum) - ay_.minimum);
  int rx = ax_.resolution, ry = ay_.resolution;
  if (rx <= 0 && ry > 0) rx = ry;  // one axis known: assume square units
  if (ry <= 0 && rx > 0) ry = rx;
  if (rx > 0) {
    mm_per_x_ = 1.0 / rx;
    mm_per_y_ = 1.0 / ry;
  } else if (options.surface_mm.width_mm > 0 && options.surface_mm.height_mm > 0) {
    mm_per_x_ = options.surface_mm.width_mm / wu;
    mm_per_y_ = options.surface_mm.height_mm / hu;
  } else {
    mm_per_x_ = mm_per_y_ = nominal_diagonal_mm / std::hypot(wu, hu);
  }
  surface_ = {wu * mm_per_x_, hu * mm_per_y_};

  int nslots = 1;
  if (multitouch_ && device.is_protocol_a()) {
    protocol_a_ = std::make_unique<ProtocolA>(device);
    nslots = ProtocolA::slots;
  } else if (multitouch_) {
    nslots = std::max(1, device.slot_count());
    if (const AbsAxis* slot = device.axis(ABS_MT_SLOT)) current_slot_ = slot->value;  // EVIOCGABS
  }
  slots_.resize(static_cast<std::size_t>(nslots));
}

MtDecoder::~MtDecoder() = default;

std::optional<TouchFrame> MtDecoder::feed(const RawEvent& ev) {
  if (!protocol_a_) return feed_slotted(ev);
  // Protocol A: a frame goes to mtdev only once complete, so a drop
  // (which loses part of one) keeps all of it out; the next full frame
  // tells the truth again.
  if (ev.type == EV_SYN && ev.code == SYN_DROPPED) {
    dropping_ = true;
    ++dropped_frames_;
    frame_a_.clear();
    return std::nullopt;
  }
  const bool report = ev.type == EV_SYN && ev.code == SYN_REPORT && ev.value == 0;
  if (dropping_) {
    if (report) dropping_ = false;
    return std::nullopt;
  }
  // ProtocolA drops what follows its events-a-frame bound: a frame that
  // never ends need not be kept whole either.
  if (report || frame_a_.size() < 2 * ProtocolA::max_frame_events) frame_a_.push_back(ev);
  if (!report) return std::nullopt;
  converted_.clear();
  for (const RawEvent& e : frame_a_) {
    // A protocol-A frame lists every contact, moved or not; mtdev passes
    // on only changes, so remember that the device did report touches.
    if (e.type == EV_SYN && e.code == SYN_MT_REPORT) touch_data_ = true;
    protocol_a_->put(e, converted_);
  }
  frame_a_.clear();
  std::optional<TouchFrame> frame;
  bool reported = false;
  for (const RawEvent& b : converted_) {
    reported |= b.type == EV_SYN && b.code == SYN_REPORT;
    if (auto f = feed_slotted(b)) frame = std::move(f);
  }
  // mtdev swallows a frame in which nothing changed; the device still said
  // its contacts were there.
  if (!reported) frame = feed_slotted(ev);
  return frame;
}

std::optional<TouchFrame> MtDecoder::feed_slotted(const RawEvent& ev) {
  // The kernel's slot selection survives a drop even where values do not:
  // follow ABS_MT_SLOT through the damaged frame, or the next events land
  // in the wrong slot.
  auto follow_slot = [this](const RawEvent& e) {
    if (e.type == EV_ABS && e.code == ABS_MT_SLOT) current_slot_ = e.value;
  };
  if (ev.type == EV_SYN && ev.code == SYN_DROPPED) {
    dropping_ = true;
    ++dropped_frames_;
    for (const RawEvent& e : pending_) follow_slot(e);
    pending_.clear();
    return std::nullopt;
  }
  if (!(ev.type == EV_SYN && ev.code == SYN_REPORT)) {
    if (dropping_)
      follow_slot(ev);
    else
      pending_.push_back(ev);
    return std::nullopt;
  }
  if (ev.value != 0) return std::nullopt;  // autorepeat reports: not a touch frame
  if (dropping_) {
    dropping_ = false;
    pending_.clear();
    // Any slot may now hold a finger we never saw land: data on it without
    // a new tracking id starts a contact.
    for (Slot& s : slots_) s.lost = true;
    return cancel_all(ev.t_us);
  }
  for (const RawEvent& e : pending_) {
    if (is_touch_event(e)) touch_data_ = true;
    apply_slotted(e);
  }
  pending_.clear();
  // Positions on an idle slot with no tracking id in the whole frame: the
  // recording began with this finger down, or it survived a drop. Either
  // way it is touching now.
  for (std::size_t i = 0; multitouch_ && i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    // ... but only once both coordinates are known: a position half lost
    // in a drop is no position.
    if (s.moved && !s.active && (!s.seen_tracking || s.lost) && s.known_x && s.known_y) {
      std::int32_t tid = s.lost ? s.tracking_id : -1;
      s.lost = false;
      begin(static_cast<int>(i), tid);
    }
    s.moved = false;
  }
  return emit(ev.t_us);
}

void MtDecoder::seed_slot(int slot, std::int32_t tracking_id, std::int32_t x, std::int32_t y, bool palm) {
  if (slot < 0 || slot >= static_cast<int>(slots_.size())) return;
  Slot& s = slots_[static_cast<std::size_t>(slot)];
  s.x = x;
  s.y = y;
  s.known_x = s.known_y = true;
  s.palm = palm;
  s.seen_tracking = true;
  if (tracking_id >= 0 && !s.active) begin(slot, tracking_id);
}

std::optional<TouchFrame> MtDecoder::cancel_all(std::int64_t t_us) {
  for (std::size_t i = 0; i < slots_.size(); ++i)
    if (slots_[i].active) end(static_cast<int>(i), true);
  return emit(t_us);
}

void MtDecoder::apply_slotted(const RawEvent& ev) {
  if (!multitouch_) {
    Slot& s = slots_[0];
    if (ev.type == EV_KEY && (ev.code == BTN_TOUCH ||
                              (ev.code == BTN_TOOL_FINGER && !device_.has(EV_KEY, BTN_TOUCH)))) {
      if (ev.value && !s.active) begin(0, -1);
      if (!ev.value && s.active) end(0, false);
    } else if (ev.type == EV_ABS && (ev.code == ABS_X || ev.code == ABS_Y)) {
      (ev.code == ABS_X ? s.x : s.y) = ev.value;
      if (s.lost && !s.active) begin(0, -1);  // still touching after a drop
    }
    if (s.active || (ev.type == EV_KEY && ev.code == BTN_TOUCH)) s.lost = false;
    return;
  }
  if (ev.type != EV_ABS) return;
  if (ev.code == ABS_MT_SLOT) {
    current_slot_ = ev.value;
    return;
  }
  if (current_slot_ < 0 || current_slot_ >= static_cast<int>(slots_.size())) {
    if (ev.code >= ABS_MT_TOUCH_MAJOR && ev.code <= ABS_MT_TOOL_Y) ++ignored_slot_events_;
    return;
  }
  Slot& s = slots_[static_cast<std::size_t>(current_slot_)];
  switch (ev.code) {
    case ABS_MT_TRACKING_ID:
      s.seen_tracking = true;
      if (ev.value == -1) {
        if (s.active) end(current_slot_, false);
        s.lost = false;
        s.tracking_id = -1;
      } else if (!s.active || s.tracking_id != ev.value) {
        if (s.active) end(current_slot_, false);
        s.lost = false;
        begin(current_slot_, ev.value);
      }
      break;
    case ABS_MT_POSITION_X:
    case ABS_MT_POSITION_Y:
      (ev.code == ABS_MT_POSITION_X ? s.x : s.y) = ev.value;
      (ev.code == ABS_MT_POSITION_X ? s.known_x : s.known_y) = true;
      s.moved = true;
      break;
    case ABS_MT_TOOL_TYPE:
      s.palm = ev.value == MT_TOOL_PALM;
      break;
    default:
      break;
  }
}

std::int32_t MtDecoder::assign_id(std::int32_t wanted) {
  auto taken = [&](std::int32_t id) {
    ++id_probes_;
    return ids_in_use_.count(id) != 0;
  };
  if (wanted >= 0 && !taken(wanted)) return wanted;
  while (taken(next_id_)) next_id_ = next_id_ == INT32_MAX ? fresh_ids : next_id_ + 1;
  const std::int32_t id = next_id_;
  next_id_ = next_id_ == INT32_MAX ? fresh_ids : next_id_ + 1;
  return id;
}

void MtDecoder::begin(int slot, std::int32_t tracking_id) {
  Slot& s = slots_[static_cast<std::size_t>(slot)];
  // Single touch has no tracking ids: number the touches 0, 1, 2, ...
  std::int32_t wanted = tracking_id;
  if (!multitouch_) wanted = single_touch_count_++;
  s.contact_id = assign_id(wanted);
  ++ids_in_use_[s.contact_id];
  s.tracking_id = tracking_id;
  s.active = true;
  s.began = true;
  touch_data_ = true;
}

void MtDecoder::end(int slot, bool cancelled) {
  Slot& s = slots_[static_cast<std::size_t>(slot)];
  ended_.push_back({slot, s, cancelled});
  s.active = false;
  s.began = false;  // the tool type stays: the kernel sends it again only when it changes
  touch_data_ = true;
}

Contact MtDecoder::contact(int slot, const Slot& s, ContactState state) const {
  Contact c;
  c.id = s.contact_id;
  c.slot = slot;
  c.state = state;
  c.palm = s.palm;
  c.x = s.x;
  c.y = s.y;
  const double cx = double(std::clamp(s.x, ax_.minimum, ax_.maximum)) - ax_.minimum;
  const double cy = double(std::clamp(s.y, ay_.minimum, ay_.maximum)) - ay_.minimum;
  c.x_mm = cx * mm_per_x_;
  c.y_mm = cy * mm_per_y_;
  c.nx = ax_.maximum > ax_.minimum ? clamp01(cx / (double(ax_.maximum) - ax_.minimum)) : 0;
  c.ny = ay_.maximum > ay_.minimum ? clamp01(cy / (double(ay_.maximum) - ay_.minimum)) : 0;
  return c;
}

std::optional<TouchFrame> MtDecoder::emit(std::int64_t t_us) {
  TouchFrame f;
  f.t_us = t_us;
  bool touched = touch_data_;
  // Slot order, a slot's ended contacts before its current one; sorting
  // keeps this linear however many contacts one frame ends.
  std::stable_sort(ended_.begin(), ended_.end(), [](const Ended& a, const Ended& b) { return a.slot < b.slot; });
  auto e = ended_.begin();
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    for (; e != ended_.end() && e->slot == static_cast<int>(i); ++e) {
      Contact c = contact(e->slot, e->state, ContactState::up);
      c.cancelled = e->cancelled;
      f.contacts.push_back(c);
    }
    Slot& s = slots_[i];
    if (s.active) f.contacts.push_back(contact(static_cast<int>(i), s, s.began ? ContactState::down : ContactState::move));
    s.began = false;
  }
  for (const Ended& gone : ended_)
    if (auto it = ids_in_use_.find(gone.state.contact_id); it != ids_in_use_.end() && --it->second == 0)
      ids_in_use_.erase(it);
  ended_.clear();
  touch_data_ = false;
  if (!touched || f.contacts.empty()) return std::nullopt;
  return f;
}

std::vector<TouchFrame> decode_all(const DeviceInfo& device, const std::vector<RawEvent>& events,
                                   DecoderOptions options) {
  MtDecoder d(device, options);
  std::vector<TouchFrame> out;
  for (const RawEvent& e : events)
    if (auto f = d.feed(e)) out.push_back(std::move(*f));
  return out;
}

}  // namespace fandeck
