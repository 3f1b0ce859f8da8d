// Writes `libinput record` YAML (format version 1), one `- evdev:` block
// per SYN_REPORT frame, as libinput record does.
#include <linux/input.h>

#include <yaml-cpp/yaml.h>

#include "daemon/recording.h"

namespace fandeck {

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
