// What an evdev device is and what it said: the description and the raw
// input_event stream, as recordings and live devices give them.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace fandeck {

struct AbsAxis {
  std::int32_t value = 0, minimum = 0, maximum = 0, fuzz = 0, flat = 0;
  std::int32_t resolution = 0;  // units per millimetre; 0 = unknown
};

struct DeviceInfo {
  std::string name;
  std::uint16_t bustype = 0, vendor = 0, product = 0, version = 0;
  std::set<int> properties;            // INPUT_PROP_*
  std::map<int, std::set<int>> codes;  // EV_* type -> supported codes
  std::map<int, AbsAxis> abs;          // ABS_* code -> axis

  bool has(int type, int code) const;
  const AbsAxis* axis(int code) const;
  // Slots the device reports (ABS_MT_SLOT max + 1), 0 when it has none.
  int slot_count() const;
  bool is_multitouch() const;  // has ABS_MT_POSITION_X/Y
  bool is_protocol_a() const;  // multitouch without slots: SYN_MT_REPORT
};

// One struct input_event, with its time in microseconds.
struct RawEvent {
  std::int64_t t_us = 0;
  std::uint16_t type = 0, code = 0;
  std::int32_t value = 0;
};

// A user-caused input problem: `where` is "path:line" (or "path"), printed
// as "path:line: reason".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& reason)
      : std::runtime_error(where + ": " + reason) {}
};

}  // namespace fandeck
