#include "tests/umock/evdev_state.h"

#include <linux/input.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace fandeck::umock {

namespace {

bool is_mt(int code) { return code >= ABS_MT_SLOT + 1 && code <= ABS_MT_TOOL_Y; }

int max_code(int type) {
  switch (type) {
    case EV_KEY: return KEY_MAX;
    case EV_REL: return REL_MAX;
    case EV_ABS: return ABS_MAX;
    case EV_MSC: return MSC_MAX;
    case EV_SW: return SW_MAX;
    case EV_LED: return LED_MAX;
    case EV_SND: return SND_MAX;
    case EV_FF: return FF_MAX;
    default: return -1;
  }
}

}  // namespace

EvdevState::EvdevState(DeviceInfo device) : device_(std::move(device)) {
  for (auto& [code, axis] : device_.abs)
    if (!is_mt(code)) abs_[code] = axis.value;
  slots_.resize(static_cast<std::size_t>(std::max(1, device_.slot_count())));
  for (auto& s : slots_)
    for (auto& [code, axis] : device_.abs)
      if (is_mt(code)) s[code] = code == ABS_MT_TRACKING_ID ? -1 : 0;
  slot_ = device_.axis(ABS_MT_SLOT) ? device_.axis(ABS_MT_SLOT)->value : 0;
}

void EvdevState::apply(const RawEvent& e) {
  std::lock_guard lock(mutex_);
  if (e.type == EV_KEY) {
    if (e.value) keys_down_.insert(e.code);
    else keys_down_.erase(e.code);
  } else if (e.type == EV_ABS && e.code == ABS_MT_SLOT) {
    if (e.value >= 0 && e.value < static_cast<int>(slots_.size())) slot_ = e.value;
    abs_[ABS_MT_SLOT] = slot_;
  } else if (e.type == EV_ABS && is_mt(e.code)) {
    if (device_.slot_count() > 0) slots_[static_cast<std::size_t>(slot_)][e.code] = e.value;
  } else if (e.type == EV_ABS) {
    abs_[e.code] = e.value;
  }
}

void EvdevState::set_grabbed(bool on) {
  std::lock_guard lock(mutex_);
  grabbed_ = on;
}

bool EvdevState::grabbed() const {
  std::lock_guard lock(mutex_);
  return grabbed_;
}

std::size_t EvdevState::arg_size(unsigned long request) {
  if (_IOC_TYPE(request) != 'E') return 0;
  return _IOC_SIZE(request);
}

long EvdevState::bits(const std::set<int>& codes, int max, std::uint8_t* buf, std::size_t size) const {
  // The kernel copies whole longs of its bitmap, at most what was asked for.
  const std::size_t bytes = ((static_cast<std::size_t>(max) + 1 + 63) / 64) * 8;
  const std::size_t n = std::min(bytes, size);
  std::memset(buf, 0, n);
  for (int c : codes)
    if (c >= 0 && static_cast<std::size_t>(c) / 8 < n) buf[c / 8] |= static_cast<std::uint8_t>(1u << (c % 8));
  return static_cast<long>(n);
}

long EvdevState::mt_slots(std::uint8_t* buf, std::size_t size) const {
  if (size < 4) return -EINVAL;
  std::uint32_t code;
  std::memcpy(&code, buf, 4);
  if (!is_mt(static_cast<int>(code)) || !device_.has(EV_ABS, static_cast<int>(code))) return -EINVAL;
  const std::size_t n = std::min(size / 4 - 1, slots_.size());
  for (std::size_t i = 0; i < n; ++i) {
    auto it = slots_[i].find(static_cast<int>(code));
    const std::int32_t v = it == slots_[i].end() ? 0 : it->second;
    std::memcpy(buf + 4 + 4 * i, &v, 4);
  }
  return 0;
}

long EvdevState::answer(unsigned long request, std::uint8_t* buf, std::size_t size, bool& handled) {
  handled = _IOC_TYPE(request) == 'E';
  if (!handled) return -ENOTTY;
  std::lock_guard lock(mutex_);
  const unsigned nr = _IOC_NR(request);
  if (_IOC_DIR(request) == _IOC_READ) {
    if (nr >= 0x20 && nr < 0x20 + EV_CNT) {  // EVIOCGBIT(type, len)
      const int type = static_cast<int>(nr - 0x20);
      if (type == 0) {
        std::set<int> types;
        for (auto& [t, codes] : device_.codes) types.insert(t);
        return bits(types, EV_MAX, buf, size);
      }
      const int max = max_code(type);
      if (max < 0) return -EINVAL;
      auto it = device_.codes.find(type);
      return bits(it == device_.codes.end() ? std::set<int>{} : it->second, max, buf, size);
    }
    if (nr >= 0x40 && nr < 0x40 + ABS_CNT) {  // EVIOCGABS(code)
      const int code = static_cast<int>(nr - 0x40);
      const AbsAxis* a = device_.axis(code);
      if (!a || size < sizeof(input_absinfo)) return -EINVAL;
      input_absinfo info{a->value, a->minimum, a->maximum, a->fuzz, a->flat, a->resolution};
      if (auto v = abs_.find(code); v != abs_.end()) info.value = v->second;
      std::memcpy(buf, &info, sizeof info);
      return 0;
    }
    switch (nr) {
      case 0x01: {  // EVIOCGVERSION
        const int version = EV_VERSION;
        std::memcpy(buf, &version, std::min(size, sizeof version));
        return 0;
      }
      case 0x02: {  // EVIOCGID
        input_id id{device_.bustype, device_.vendor, device_.product, device_.version};
        std::memcpy(buf, &id, std::min(size, sizeof id));
        return 0;
      }
      case 0x06: {  // EVIOCGNAME(len): the name and its NUL, cut to len
        const std::size_t n = std::min(size, device_.name.size() + 1);
        std::memcpy(buf, device_.name.c_str(), n);
        return static_cast<long>(n);
      }
      case 0x07:  // EVIOCGPHYS
      case 0x08:  // EVIOCGUNIQ
        return -ENOENT;
      case 0x09: return bits(device_.properties, INPUT_PROP_MAX, buf, size);  // EVIOCGPROP
      case 0x0a: return mt_slots(buf, size);                                   // EVIOCGMTSLOTS
      case 0x18: return bits(keys_down_, KEY_MAX, buf, size);                  // EVIOCGKEY
      case 0x19: return bits({}, LED_MAX, buf, size);                          // EVIOCGLED
      case 0x1a: return bits({}, SND_MAX, buf, size);                          // EVIOCGSND
      case 0x1b: return bits({}, SW_MAX, buf, size);                           // EVIOCGSW
      default: return -EINVAL;
    }
  }
  if (request == EVIOCSCLOCKID || request == EVIOCREVOKE) return 0;
  if (nr >= 0xc0 && nr < 0xc0 + ABS_CNT) return 0;  // EVIOCSABS: accepted, the description stays
  return -EINVAL;
}

}  // namespace fandeck::umock
