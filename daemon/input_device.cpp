#include "daemon/input_device.h"

#include <linux/input.h>

namespace fandeck {

bool DeviceInfo::has(int type, int code) const {
  auto it = codes.find(type);
  return it != codes.end() && it->second.count(code) > 0;
}

const AbsAxis* DeviceInfo::axis(int code) const {
  auto it = abs.find(code);
  return it == abs.end() ? nullptr : &it->second;
}

int DeviceInfo::slot_count() const {
  const AbsAxis* s = axis(ABS_MT_SLOT);
  if (!s || s->maximum < s->minimum) return 0;
  const std::int64_t n = std::int64_t(s->maximum) - s->minimum + 1;
  return n > 1'000'000 ? 1'000'000 : static_cast<int>(n);  // absurd either way; no overflow
}

bool DeviceInfo::is_multitouch() const {
  return axis(ABS_MT_POSITION_X) && axis(ABS_MT_POSITION_Y);
}

bool DeviceInfo::is_protocol_a() const {
  return is_multitouch() && slot_count() == 0;
}

}  // namespace fandeck
