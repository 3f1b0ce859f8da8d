#include "daemon/protocol_a.h"

#include <linux/input.h>
#include <mtdev-plumbing.h>
#include <mtdev.h>

#include <algorithm>

namespace fandeck {

namespace {
void delete_mtdev(::mtdev* m) {
  if (m) mtdev_close_delete(m);  // close frees what mtdev_init allocated
}
}  // namespace

ProtocolA::ProtocolA(const DeviceInfo& device) : mtdev_(mtdev_new(), delete_mtdev) {
  ::mtdev* m = mtdev_.get();
  if (!m || mtdev_init(m) != 0) throw InputError(device.name, "cannot initialise mtdev");
  // No file descriptor to ask: describe the device to mtdev by hand.
  for (auto& [code, a] : device.abs) {
    if (code < ABS_MT_TOUCH_MAJOR || code > ABS_MT_TOOL_Y) continue;
    mtdev_set_mt_event(m, code, 1);
    mtdev_set_abs_minimum(m, code, a.minimum);
    mtdev_set_abs_maximum(m, code, a.maximum);
    mtdev_set_abs_fuzz(m, code, a.fuzz);
    mtdev_set_abs_resolution(m, code, a.resolution);
  }
  m->caps.has_mtdata = 1;
  m->caps.has_slot = 0;
  m->caps.slot.minimum = 0;
  m->caps.slot.maximum = slots - 1;
  if (device.abs.count(ABS_MT_TRACKING_ID)) contact_cap_ = max_contacts / 2;
}

ProtocolA::~ProtocolA() = default;

bool ProtocolA::admit(const RawEvent& ev) {
  // libmtdev looks EV_ABS codes up in a table of ABS_CNT entries.
  if (ev.type == EV_ABS && ev.code > ABS_MAX) return false;
  if (ev.type == EV_SYN && ev.code == SYN_REPORT) {
    frame_contacts_ = frame_passed_ = frame_events_ = 0;
    return true;
  }
  const bool report = ev.type == EV_SYN && ev.code == SYN_MT_REPORT;
  const bool mt = report || (ev.type == EV_ABS && ev.code >= ABS_MT_TOUCH_MAJOR && ev.code <= ABS_MT_TOOL_Y);
  if (frame_events_ >= max_frame_events || (mt && frame_contacts_ >= contact_cap_) ||
      (!mt && frame_passed_ >= max_passed_events)) {
    ++dropped_events_;
    return false;
  }
  ++frame_events_;
  if (report) ++frame_contacts_;
  if (!mt) ++frame_passed_;
  return true;
}

void ProtocolA::put(const RawEvent& ev, std::vector<RawEvent>& out) {
  if (!admit(ev)) return;
  input_event in{};
  in.input_event_sec = static_cast<decltype(in.input_event_sec)>(ev.t_us / 1'000'000);
  in.input_event_usec = static_cast<decltype(in.input_event_usec)>(ev.t_us % 1'000'000);
  in.type = ev.type;
  in.code = ev.code;
  in.value = ev.value;
  mtdev_put_event(mtdev_.get(), &in);
  const std::size_t first = out.size();
  while (!mtdev_empty(mtdev_.get())) {
    input_event o{};
    mtdev_get_event(mtdev_.get(), &o);
    out.push_back({static_cast<std::int64_t>(o.input_event_sec) * 1'000'000 + o.input_event_usec,
                   o.type, o.code, o.value});
  }
  // mtdev sends a slot's tracking id after its position; the kernel, and
  // tools written against it (libinput's), expect it first. Only the MT
  // events move: a button passed on before them keeps its place.
  auto is_mt = [](const RawEvent& e) { return e.type == EV_ABS && e.code >= ABS_MT_SLOT && e.code <= ABS_MT_TOOL_Y; };
  auto begin = std::find_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), is_mt);
  while (begin != out.end()) {
    auto end = std::find_if(begin + 1, out.end(), [](const RawEvent& e) {
      return e.type == EV_ABS && e.code == ABS_MT_SLOT;
    });
    std::stable_partition(begin, end, [](const RawEvent& e) {
      return e.type == EV_ABS && (e.code == ABS_MT_SLOT || e.code == ABS_MT_TRACKING_ID);
    });
    begin = end;
  }
  // mtdev stamps what it makes with the SYN_REPORT's time and passes other
  // events on with their own: never let time run backwards in between.
  for (std::size_t i = first; i < out.size(); ++i) {
    out[i].t_us = std::max(out[i].t_us, last_t_us_);
    last_t_us_ = out[i].t_us;
  }
}

DeviceInfo ProtocolA::slotted(const DeviceInfo& device) {
  DeviceInfo d = device;
  d.abs[ABS_MT_SLOT] = AbsAxis{0, 0, slots - 1, 0, 0, 0};
  d.abs[ABS_MT_TRACKING_ID] = AbsAxis{0, 0, 65535, 0, 0, 0};
  d.codes[EV_ABS].insert(ABS_MT_SLOT);
  d.codes[EV_ABS].insert(ABS_MT_TRACKING_ID);
  return d;
}

Recording to_protocol_b(const Recording& rec) {
  Recording b;
  b.path = rec.path;
  b.format = rec.format;
  b.damage = rec.damage;
  b.device = ProtocolA::slotted(rec.device);
  ProtocolA conv(rec.device);
  for (const RawEvent& e : rec.events) conv.put(e, b.events);
  return b;
}

}  // namespace fandeck
