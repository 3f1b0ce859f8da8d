// evemu-record text: "N:", "I:", "P:", "B:", "A:" lines describe the device,
// "E: sec.usec type code value" lines are events (type and code in hex, the
// value decimal). evemu 1.0/1.1 "A:" lines have four numbers, 1.2+ five
// (resolution). Comments start with '#'.
#include <linux/input.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "daemon/recording.h"

namespace fandeck {

namespace {

constexpr std::size_t max_line = 4096;   // far above any real evemu line
constexpr int max_type = EV_MAX, max_code = KEY_MAX;
constexpr std::size_t max_prop_bytes = 64;

std::string strip_comment(std::string s) {
  auto comment = s.find('#');
  if (comment != std::string::npos) s.erase(comment);
  return s;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

std::vector<std::string> fields(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

bool parse_int(const std::string& s, long long& v, int base) {
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v, base);
  return ec == std::errc() && p == e;
}

struct Reader {
  std::string path;
  Recording rec;
  std::map<int, std::vector<std::uint8_t>> bits;  // B: bytes per type
  std::vector<std::uint8_t> props;                // P: bytes
  bool saw_device = false;
  bool have_t0 = false;
  long long t0_us = 0;
  long long last_us = 0;
  int last_event_line = 0;

  [[noreturn]] void fail(int line, const std::string& why) {
    throw InputError(path + ":" + std::to_string(line), why);
  }

  long long number(int line, const std::string& s, int base, long long lo, long long hi,
                   const char* what) {
    long long v = 0;
    if (!parse_int(s, v, base)) fail(line, std::string("bad ") + what + " '" + s + "'");
    if (v < lo || v > hi) fail(line, std::string(what) + " " + s + " out of range");
    return v;
  }

  void device_line(int line, char tag, const std::vector<std::string>& f,
                   const std::string& rest) {
    saw_device = true;
    switch (tag) {
      case 'N': rec.device.name = rest; break;
      case 'I': {
        if (f.size() != 4) fail(line, "I: needs bus, vendor, product and version");
        std::uint16_t* ids[] = {&rec.device.bustype, &rec.device.vendor, &rec.device.product,
                                &rec.device.version};
        for (int i = 0; i < 4; ++i)
          *ids[i] = static_cast<std::uint16_t>(number(line, f[i], 16, 0, 0xffff, "id"));
        break;
      }
      case 'P':
        // evemu writes the property bitmask 8 bytes a line; no kernel has
        // more than INPUT_PROP_CNT bits, nor evemu more than 64 bytes of them.
        if (props.size() + f.size() > max_prop_bytes) fail(line, "P: property bitmask longer than any device has");
        for (auto& b : f) props.push_back(static_cast<std::uint8_t>(number(line, b, 16, 0, 255, "byte")));
        break;
      case 'B': {
        if (f.empty()) fail(line, "B: needs an event type");
        int type = static_cast<int>(number(line, f[0], 16, 0, max_type, "event type"));
        auto& v = bits[type];
        if (v.size() + f.size() - 1 > (max_code + 1) / 8)
          fail(line, "B: bitmask longer than any event type has codes");
        for (std::size_t i = 1; i < f.size(); ++i)
          v.push_back(static_cast<std::uint8_t>(number(line, f[i], 16, 0, 255, "byte")));
        break;
      }
      case 'A': {
        if (f.size() != 5 && f.size() != 6) fail(line, "A: needs code, min, max, fuzz, flat [, resolution]");
        int code = static_cast<int>(number(line, f[0], 16, 0, ABS_MAX, "axis code"));
        AbsAxis a;
        a.minimum = static_cast<std::int32_t>(number(line, f[1], 10, INT32_MIN, INT32_MAX, "minimum"));
        a.maximum = static_cast<std::int32_t>(number(line, f[2], 10, INT32_MIN, INT32_MAX, "maximum"));
        a.fuzz = static_cast<std::int32_t>(number(line, f[3], 10, INT32_MIN, INT32_MAX, "fuzz"));
        a.flat = static_cast<std::int32_t>(number(line, f[4], 10, INT32_MIN, INT32_MAX, "flat"));
        if (f.size() == 6)
          a.resolution = static_cast<std::int32_t>(number(line, f[5], 10, 0, INT32_MAX, "resolution"));
        if (a.maximum < a.minimum) fail(line, "axis maximum below minimum");
        if (code == ABS_MT_SLOT && (a.minimum != 0 || a.maximum > 255))
          fail(line, "absurd ABS_MT_SLOT range (slots must count from 0, at most 256)");
        rec.device.abs[code] = a;
        break;
      }
      default: break;  // L: (LEDs), S: (switches): state we do not need
    }
  }

  // Returns false (after setting damage) when the event line is bad.
  bool event_line(int line, const std::vector<std::string>& f) {
    auto damaged = [&](const std::string& why) {
      rec.damage = path + ":" + std::to_string(line) + ": " + why;
      return false;
    };
    if (f.size() != 4) return damaged("E: needs time, type, code and value");
    const std::string& t = f[0];
    auto dot = t.find('.');
    long long sec = 0, usec = 0;
    if (dot == std::string::npos || !parse_int(t.substr(0, dot), sec, 10) || sec < 0 ||
        sec > 4'000'000'000LL)
      return damaged("bad timestamp '" + t + "'");
    std::string frac = t.substr(dot + 1);
    if (frac.empty() || frac.size() > 9 || !parse_int(frac, usec, 10) || usec < 0)
      return damaged("bad timestamp '" + t + "'");
    for (std::size_t n = frac.size(); n < 6; ++n) usec *= 10;
    for (std::size_t n = frac.size(); n > 6; --n) usec /= 10;
    long long type = 0, code = 0, value = 0;
    if (!parse_int(f[1], type, 16) || type < 0 || type > max_type)
      return damaged("bad event type '" + f[1] + "'");
    if (!parse_int(f[2], code, 16) || code < 0 || code > max_code)
      return damaged("bad event code '" + f[2] + "'");
    if (auto why = event_code_problem(static_cast<int>(type), static_cast<int>(code)); !why.empty())
      return damaged(why);
    if (!parse_int(f[3], value, 10) || value < INT32_MIN || value > INT32_MAX)
      return damaged("bad event value '" + f[3] + "'");
    long long us = sec * 1'000'000 + usec;
    if (!have_t0) { have_t0 = true; t0_us = us; last_us = us; }
    // evemu stamps with CLOCK_REALTIME, which can step back (NTP): time
    // never runs backwards here, an earlier stamp counts as the previous one.
    us = std::max(us, last_us);
    last_us = us;
    rec.events.push_back({us - t0_us, static_cast<std::uint16_t>(type),
                          static_cast<std::uint16_t>(code), static_cast<std::int32_t>(value)});
    return true;
  }

  void read(const std::string& file, bool events_allowed, bool device_allowed) {
    path = file;
    ++rec.parse_passes;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "cannot open file");
    std::string raw;
    int line = 0;
    while (std::getline(in, raw)) {
      ++line;
      if (raw.size() > max_line) {
        if (!rec.events.empty()) { rec.damage = file + ":" + std::to_string(line) + ": line too long"; return; }
        fail(line, "line too long");
      }
      if (raw.find('\0') != std::string::npos) {
        if (!rec.events.empty()) { rec.damage = file + ":" + std::to_string(line) + ": binary data"; return; }
        fail(line, "binary data, not an evemu recording");
      }
      std::string s = trim(raw);
      if (s.empty() || s[0] == '#') continue;
      if (s.size() < 2 || s[1] != ':') {
        if (!rec.events.empty()) { rec.damage = file + ":" + std::to_string(line) + ": unrecognised line"; return; }
        fail(line, "unrecognised line (not evemu: expected N:, I:, P:, B:, A: or E:)");
      }
      char tag = s[0];
      std::string rest = trim(tag == 'N' ? s.substr(2) : strip_comment(s.substr(2)));
      auto f = fields(rest);
      if (tag == 'E') {
        if (!events_allowed) fail(line, "events in a device description file");
        if (!event_line(line, f)) return;
        last_event_line = line;
      } else if (std::strchr("NIPBALS", tag)) {
        if (!device_allowed) fail(line, "device description in an events-only file (use it as --desc)");
        if (!rec.events.empty()) {  // a second device, or a pasted file: keep what came before
          rec.damage = file + ":" + std::to_string(line) + ": device description after the events";
          return;
        }
        device_line(line, tag, f, rest);
      } else {
        if (!rec.events.empty()) { rec.damage = file + ":" + std::to_string(line) + ": unrecognised line"; return; }
        fail(line, std::string("unknown line type '") + tag + ":'");
      }
    }
    if (in.bad()) throw InputError(file, "read error");
    if (events_allowed && !rec.damage && !rec.events.empty()) {
      const RawEvent& last = rec.events.back();
      if (!(last.type == EV_SYN && last.code == SYN_REPORT))
        rec.damage = file + ":" + std::to_string(last_event_line) + ": ends inside a frame (no SYN_REPORT after it)";
    }
  }

  void finish_device(const std::string& desc_file) {
    if (!saw_device) throw InputError(desc_file, "no device description (N:, I:, B:, A: lines)");
    for (auto& [type, bytes] : bits)
      for (std::size_t i = 0; i < bytes.size(); ++i)
        for (int b = 0; b < 8; ++b) {
          const int code = static_cast<int>(i * 8 + b);
          if ((bytes[i] & (1u << b)) && event_code_problem(type, code).empty()) rec.device.codes[type].insert(code);
        }
    for (std::size_t i = 0; i < props.size(); ++i)
      for (int b = 0; b < 8; ++b)
        if ((props[i] & (1u << b)) && i * 8 + b <= INPUT_PROP_MAX) rec.device.properties.insert(static_cast<int>(i * 8 + b));
    // An axis described by an A: line exists even if its B: bit is missing.
    for (auto& [code, a] : rec.device.abs) rec.device.codes[EV_ABS].insert(code);
    // B: bits for an axis without an A: line: the kernel always has absinfo.
    for (int code : rec.device.codes[EV_ABS]) rec.device.abs.try_emplace(code);
  }
};

}  // namespace

Recording read_evemu(const std::string& path, const std::string& desc_path) {
  Reader r;
  if (desc_path.empty()) {
    r.read(path, true, true);
    r.finish_device(path);
  } else {
    r.read(desc_path, false, true);
    r.finish_device(desc_path);
    r.read(path, true, false);
  }
  r.rec.path = path;
  r.rec.format = RecordingFormat::evemu;
  return std::move(r.rec);
}

}  // namespace fandeck
