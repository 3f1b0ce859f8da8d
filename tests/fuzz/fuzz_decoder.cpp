// libFuzzer target: the MT decoder fed arbitrary event sequences, for a
// protocol B, a protocol A and a single-touch device.
//
// Input: byte 0 picks the device (low 2 bits: B, A, single touch; the rest:
// B's slot count), then 7 bytes per event:
//   kind, code, value (4 bytes, little endian), time step (signed: time
//   may run backwards or jump by hours).
// kind & 3: 0 EV_SYN, 1 EV_KEY (touch buttons), 2 EV_ABS (any axis, also
// past ABS_MAX), 3 raw type; kind & 0x80: a live-device call instead
// (seed_slot, cancel_all or discard_partial_frame).
#include <linux/input.h>

#include <cstdint>
#include <cstring>

#include "daemon/mt_decoder.h"

using namespace fandeck;

namespace {

DeviceInfo device(std::uint8_t pick) {
  DeviceInfo d;
  const int mode = pick & 3;
  if (mode == 2) {
    d.abs[ABS_X] = AbsAxis{0, 0, 4095, 0, 0, 0};
    d.abs[ABS_Y] = AbsAxis{0, 0, 4095, 0, 0, 0};
    d.codes[EV_KEY].insert(BTN_TOUCH);
  } else {
    d.abs[ABS_MT_POSITION_X] = AbsAxis{0, 0, 4095, 0, 0, 10};
    d.abs[ABS_MT_POSITION_Y] = AbsAxis{0, 0, 2047, 0, 0, 10};
    d.abs[ABS_MT_TOOL_TYPE] = AbsAxis{0, 0, 2, 0, 0, 0};
    if (mode != 1) {
      d.abs[ABS_MT_SLOT] = AbsAxis{0, 0, (pick >> 2) & 15, 0, 0, 0};
      d.abs[ABS_MT_TRACKING_ID] = AbsAxis{0, 0, 65535, 0, 0, 0};
    }
  }
  for (auto& [code, a] : d.abs) d.codes[EV_ABS].insert(code);
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  MtDecoder dec(device(data[0]));
  std::int64_t t = 0;
  static const std::uint16_t keys[] = {BTN_TOUCH, BTN_TOOL_FINGER, BTN_TOOL_DOUBLETAP, BTN_TOOL_TRIPLETAP,
                                       BTN_TOOL_QUADTAP, BTN_TOOL_QUINTTAP, BTN_TOOL_PEN, BTN_LEFT};
  for (std::size_t i = 1; i + 7 <= size; i += 7) {
    const std::uint8_t kind = data[i], code = data[i + 1];
    std::int32_t value;
    std::memcpy(&value, data + i + 2, 4);
    const auto step = static_cast<std::int8_t>(data[i + 6]);
    t += step == -128 ? 3'600'000'000LL : step * 1000;  // -128: an hour forward
    if (kind & 0x80) {
      if ((kind & 3) == 0) dec.seed_slot(code % 20, value % 70000, value, value >> 8, code & 1);
      if ((kind & 3) == 1) dec.cancel_all(t);
      if ((kind & 3) == 2) dec.discard_partial_frame();
      continue;
    }
    RawEvent e{t, 0, 0, value};
    switch (kind & 3) {
      case 0: e.type = EV_SYN, e.code = code & 3, e.value = (kind & 0x40) ? value : 0; break;
      case 1: e.type = EV_KEY, e.code = keys[code & 7], e.value = value & 1; break;
      case 2: e.type = EV_ABS, e.code = (kind & 0x40) ? code : code & 0x3f; break;
      default: e.type = code & 0x1f, e.code = static_cast<std::uint16_t>(value & 0x3ff); break;
    }
    dec.feed(e);
  }
  return 0;
}
