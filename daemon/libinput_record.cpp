// `libinput record` YAML (format version 1, the only one libinput has
// written, from 1.11 to today), read and written with yaml-cpp:
//
//   version: 1
//   ndevices: 1
//   devices:
//   - node: /dev/input/event5
//     evdev:
//       name: "..."            id: [bus, vendor, product, version]
//       codes: {type: [code, ...]}
//       absinfo: {code: [min, max, fuzz, flat, resolution]}
//       properties: [prop, ...]
//     events:
//     - evdev:
//       - [sec, usec, type, code, value]
//     - libinput: ...        (with --with-libinput; ignored)
#include <linux/input.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "daemon/recording.h"

namespace fandeck {

namespace {

std::string where(const std::string& path, const YAML::Node& n) {
  return path + ":" + std::to_string(n.Mark().line + 1);
}

template <typename T>
T scalar(const std::string& path, const YAML::Node& n, const char* what) {
  if (!n || !n.IsScalar()) throw InputError(where(path, n), std::string(what) + " must be a number");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(where(path, n), std::string(what) + " '" + n.Scalar() + "' is not a valid number");
  }
}

bool is_touch(const YAML::Node& dev) {
  const YAML::Node evdev = dev["evdev"];
  if (!evdev.IsMap()) return false;
  const YAML::Node abs = evdev["absinfo"];
  if (!abs || !abs.IsMap()) return false;
  for (auto it : abs) {
    int code = -1;
    try { code = it.first.as<int>(); } catch (const YAML::Exception&) {}
    if (code == ABS_MT_POSITION_X || code == ABS_X) return true;
  }
  return false;
}

DeviceInfo read_device(const std::string& path, const YAML::Node& dev) {
  const YAML::Node evdev = dev["evdev"];
  if (!evdev || !evdev.IsMap()) throw InputError(where(path, dev), "device has no evdev map");
  DeviceInfo d;
  if (evdev["name"]) d.name = evdev["name"].as<std::string>("");
  if (const YAML::Node id = evdev["id"]) {
    if (!id.IsSequence() || id.size() != 4) throw InputError(where(path, id), "id must be [bus, vendor, product, version]");
    d.bustype = scalar<std::uint16_t>(path, id[0], "bus");
    d.vendor = scalar<std::uint16_t>(path, id[1], "vendor");
    d.product = scalar<std::uint16_t>(path, id[2], "product");
    d.version = scalar<std::uint16_t>(path, id[3], "version");
  }
  const YAML::Node codes = evdev["codes"];
  if (!codes || !codes.IsMap()) throw InputError(where(path, evdev), "evdev section has no codes map");
  for (auto it : codes) {
    int type = scalar<int>(path, it.first, "event type");
    if (type < 0 || type > EV_MAX) throw InputError(where(path, it.first), "event type out of range");
    if (!it.second.IsSequence()) throw InputError(where(path, it.second), "codes must be a list");
    auto& set = d.codes[type];
    for (auto c : it.second) {
      int code = scalar<int>(path, c, "event code");
      if (code < 0 || code > KEY_MAX) throw InputError(where(path, c), "event code out of range");
      set.insert(code);
    }
  }
  if (const YAML::Node abs = evdev["absinfo"]) {
    if (!abs.IsMap()) throw InputError(where(path, abs), "absinfo must be a map");
    for (auto it : abs) {
      int code = scalar<int>(path, it.first, "axis code");
      if (code < 0 || code > ABS_MAX) throw InputError(where(path, it.first), "axis code out of range");
      const YAML::Node v = it.second;
      if (!v.IsSequence() || (v.size() != 5 && v.size() != 4))
        throw InputError(where(path, v), "absinfo must be [min, max, fuzz, flat, resolution]");
      AbsAxis a;
      a.minimum = scalar<std::int32_t>(path, v[0], "minimum");
      a.maximum = scalar<std::int32_t>(path, v[1], "maximum");
      a.fuzz = scalar<std::int32_t>(path, v[2], "fuzz");
      a.flat = scalar<std::int32_t>(path, v[3], "flat");
      if (v.size() == 5) a.resolution = scalar<std::int32_t>(path, v[4], "resolution");
      if (a.maximum < a.minimum) throw InputError(where(path, v), "axis maximum below minimum");
      if (a.resolution < 0) throw InputError(where(path, v), "negative resolution");
      if (code == ABS_MT_SLOT && (a.minimum != 0 || a.maximum > 255))
        throw InputError(where(path, v), "absurd ABS_MT_SLOT range (slots must count from 0, at most 256)");
      d.abs[code] = a;
      d.codes[EV_ABS].insert(code);
    }
  }
  if (const YAML::Node props = evdev["properties"]) {
    if (!props.IsSequence()) throw InputError(where(path, props), "properties must be a list");
    for (auto p : props) d.properties.insert(scalar<int>(path, p, "property"));
  }
  return d;
}

// Reads the events; the first bad one stops reading and sets the damage.
// `max_events` bounds what a file of this size can honestly hold: YAML
// aliases could otherwise expand a small file into billions of events.
void read_events(const std::string& path, const YAML::Node& events, Recording& rec, std::size_t max_events) {
  if (!events) return;
  if (!events.IsSequence()) throw InputError(where(path, events), "events must be a list");
  bool have_t0 = false;
  long long t0 = 0, last = 0;
  int last_line = 0;
  for (auto block : events) {
    const YAML::Node evdev = block.IsMap() ? block["evdev"] : YAML::Node();
    if (!evdev) continue;  // libinput: / hid: blocks carry no evdev events
    if (!evdev.IsSequence()) { rec.damage = where(path, evdev) + ": evdev events must be a list"; return; }
    for (auto e : evdev) {
      if (rec.events.size() >= max_events) {
        rec.damage = where(path, e) + ": more events than the file can hold (YAML aliases?)";
        return;
      }
      int line = e.Mark().line + 1;
      try {
        if (!e.IsSequence() || e.size() != 5)
          throw InputError(where(path, e), "event must be [sec, usec, type, code, value]");
        long long sec = scalar<long long>(path, e[0], "seconds");
        long long usec = scalar<long long>(path, e[1], "microseconds");
        int type = scalar<int>(path, e[2], "event type");
        int code = scalar<int>(path, e[3], "event code");
        std::int32_t value = scalar<std::int32_t>(path, e[4], "event value");
        if (sec < 0 || sec > 4'000'000'000LL || usec < 0 || usec > 999'999)
          throw InputError(where(path, e), "timestamp out of range");
        if (type < 0 || type > EV_MAX || code < 0 || code > KEY_MAX)
          throw InputError(where(path, e), "event type or code out of range");
        long long us = sec * 1'000'000 + usec;
        if (!have_t0) { have_t0 = true; t0 = last = us; }
        us = std::max(us, last);  // time never runs backwards (see evemu.cpp)
        last = us;
        last_line = line;
        rec.events.push_back({us - t0, static_cast<std::uint16_t>(type),
                              static_cast<std::uint16_t>(code), value});
      } catch (const InputError& err) {
        rec.damage = err.what();
        return;
      }
    }
  }
  if (!rec.events.empty() && !(rec.events.back().type == EV_SYN && rec.events.back().code == SYN_REPORT))
    rec.damage = path + ":" + std::to_string(last_line) + ": ends inside a frame (no SYN_REPORT after it)";
}

Recording parse(const std::string& path, const YAML::Node& root, std::size_t max_events) {
  if (!root.IsMap()) throw InputError(path + ":1", "not a libinput recording (expected a YAML map)");
  const YAML::Node version = root["version"];
  if (!version) throw InputError(path + ":1", "no 'version' key: not a libinput recording");
  int v = scalar<int>(path, version, "version");
  if (v != 1) throw InputError(where(path, version), "unsupported libinput record version " + std::to_string(v));
  const YAML::Node devices = root["devices"];
  if (!devices || !devices.IsSequence() || devices.size() == 0)
    throw InputError(path + ":1", "no devices in the recording");
  // A recording of several devices (libinput record --all): take the first
  // touch device.
  YAML::Node dev = devices[0];
  for (std::size_t i = 0; i < devices.size(); ++i)
    if (devices[i].IsMap() && is_touch(devices[i])) { dev = devices[i]; break; }

  if (!dev.IsMap()) throw InputError(where(path, dev), "device entry must be a map");
  Recording rec;
  rec.path = path;
  rec.format = RecordingFormat::libinput_record;
  rec.device = read_device(path, dev);
  read_events(path, dev["events"], rec, max_events);
  return rec;
}

}  // namespace

Recording read_libinput_record(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream buf;
  buf << in.rdbuf();
  std::string text = buf.str();
  if (text.find('\0') != std::string::npos) {
    auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find('\0')), '\n');
    throw InputError(path + ":" + std::to_string(line), "binary data, not a libinput recording");
  }
  try {
    return parse(path, YAML::Load(text), text.size() / 8 + 16);
  } catch (const YAML::ParserException& e) {
    // Truncated or damaged YAML: parse the part before the damage, so a
    // recording cut off mid-write still yields its events.
    std::string reason = path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg;
    // yaml-cpp may name the line after the damage (an unclosed list is
    // noticed at the end of the file): step back a few lines until the rest
    // parses.
    for (int keep = e.mark.line; keep > 0 && keep >= e.mark.line - 8; --keep) {
      std::size_t cut = 0;
      for (int l = 0; l < keep && cut != std::string::npos; ++l) cut = text.find('\n', cut) + 1;
      if (cut == std::string::npos || cut == 0) break;
      try {
        Recording rec = parse(path, YAML::Load(text.substr(0, cut)), text.size() / 8 + 16);
        if (!rec.events.empty()) {
          rec.damage = reason;
          return rec;
        }
      } catch (const YAML::Exception&) {
      } catch (const InputError&) {
      }
    }
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), e.msg);
  }
}

void write_libinput_record(const Recording& rec, std::ostream& out) {
  const DeviceInfo& d = rec.device;
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "version" << YAML::Value << 1;
  y << YAML::Key << "ndevices" << YAML::Value << 1;
  y << YAML::Key << "libinput" << YAML::Value << YAML::BeginMap
    << YAML::Key << "version" << YAML::Value << YAML::DoubleQuoted << "fandeck convert"
    << YAML::Key << "git" << YAML::Value << YAML::DoubleQuoted << "unknown" << YAML::EndMap;
  y << YAML::Key << "system" << YAML::Value << YAML::BeginMap
    << YAML::Key << "kernel" << YAML::Value << YAML::DoubleQuoted << "unknown"
    << YAML::Key << "dmi" << YAML::Value << YAML::DoubleQuoted << "unknown" << YAML::EndMap;
  y << YAML::Key << "devices" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "node" << YAML::Value << "/dev/input/event0";
  y << YAML::Key << "evdev" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << d.name;
  y << YAML::Key << "id" << YAML::Value << YAML::Flow << YAML::BeginSeq << d.bustype << d.vendor
    << d.product << d.version << YAML::EndSeq;
  y << YAML::Key << "codes" << YAML::Value << YAML::BeginMap;
  for (auto& [type, set] : d.codes) {
    y << YAML::Key << type << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int c : set) y << c;
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
  y << YAML::Key << "absinfo" << YAML::Value << YAML::BeginMap;
  for (auto& [code, a] : d.abs)
    y << YAML::Key << code << YAML::Value << YAML::Flow << YAML::BeginSeq << a.minimum << a.maximum
      << a.fuzz << a.flat << a.resolution << YAML::EndSeq;
  y << YAML::EndMap;
  y << YAML::Key << "properties" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int p : d.properties) y << p;
  y << YAML::EndSeq << YAML::EndMap;  // evdev
  y << YAML::Key << "udev" << YAML::Value << YAML::BeginMap << YAML::Key << "properties"
    << YAML::Value << YAML::BeginSeq << "ID_INPUT=1" << "ID_INPUT_TOUCHSCREEN=1" << YAML::EndSeq
    << YAML::EndMap;
  y << YAML::Key << "events" << YAML::Value << YAML::BeginSeq;
  std::size_t i = 0;
  while (i < rec.events.size()) {
    y << YAML::BeginMap << YAML::Key << "evdev" << YAML::Value << YAML::BeginSeq;
    for (; i < rec.events.size(); ++i) {
      const RawEvent& e = rec.events[i];
      y << YAML::Flow << YAML::BeginSeq << e.t_us / 1'000'000 << e.t_us % 1'000'000 << e.type
        << e.code << e.value << YAML::EndSeq;
      if (e.type == EV_SYN && e.code == SYN_REPORT) { ++i; break; }
    }
    y << YAML::EndSeq << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::EndMap << YAML::EndSeq;  // device, devices
  y << YAML::EndMap;
  out << "# libinput record\n" << y.c_str() << "\n";
}

}  // namespace fandeck
