// What a mocked evdev node holds, as the kernel's evdev keeps it: the
// device description plus the live state every written event updates. The
// ioctl answers (EVIOCG*) read it, so a SYN_DROPPED resync sees the true
// state, as libevdev would on a real device.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "daemon/input_device.h"

namespace fandeck::umock {

class EvdevState {
 public:
  explicit EvdevState(DeviceInfo device);

  void apply(const RawEvent& e);  // what the kernel does as it sends the event
  // Answers one evdev ioctl into `buf` (the caller's memory, `size` bytes):
  // the ioctl's return value, or -errno. `handled` is false for requests
  // that are not evdev's (a tty's TCGETS, say): the node then answers ENOTTY.
  long answer(unsigned long request, std::uint8_t* buf, std::size_t size, bool& handled);
  static std::size_t arg_size(unsigned long request);  // bytes the ioctl reads or writes
  void set_grabbed(bool on);  // EVIOCGRAB: its argument is the value, not a pointer
  bool grabbed() const;

  const DeviceInfo& device() const { return device_; }

 private:
  long bits(const std::set<int>& codes, int max, std::uint8_t* buf, std::size_t size) const;
  long mt_slots(std::uint8_t* buf, std::size_t size) const;

  mutable std::mutex mutex_;  // written by the test, read by umockdev's worker thread
  DeviceInfo device_;
  std::map<int, std::int32_t> abs_;                  // non-MT axes' values
  std::vector<std::map<int, std::int32_t>> slots_;   // MT axes per slot
  int slot_ = 0;
  std::set<int> keys_down_;
  bool grabbed_ = false;
};

}  // namespace fandeck::umock
