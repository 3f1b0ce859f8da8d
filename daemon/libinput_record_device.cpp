#include "daemon/libinput_record_device.h"

#include <linux/input.h>

#include <charconv>
#include <cstdint>

#include <yaml-cpp/yaml.h>

#include "daemon/recording.h"

namespace fandeck::record_yaml {

template <typename T>
bool to_number(const std::string& s, T& out) {
  const char* b = s.data();
  const char* e = b + s.size();
  auto [p, ec] = std::from_chars(b, e, out);
  if (ec == std::errc() && p == e) return true;
  try {
    out = YAML::Node(s).as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

template <typename T>
T number(const std::string& path, const YamlNode* n, int line, const char* what) {
  if (!n || !n->is_scalar()) throw InputError(where(path, n ? n->line : line), std::string(what) + " must be a number");
  T v{};
  if (!to_number(n->value, v))
    throw InputError(where(path, n->line), std::string(what) + " '" + n->value + "' is not a valid number");
  return v;
}

template bool to_number<int>(const std::string&, int&);
template bool to_number<long long>(const std::string&, long long&);
template int number<int>(const std::string&, const YamlNode*, int, const char*);
template long long number<long long>(const std::string&, const YamlNode*, int, const char*);

bool is_touch(const YamlNode* evdev) {
  if (!evdev || !evdev->is_map()) return false;
  const YamlNode* abs = evdev->get("absinfo");
  if (!abs || !abs->is_map()) return false;
  for (std::size_t i = 0; i < abs->items.size(); i += 2) {
    int code = -1;
    if (abs->items[i]->is_scalar() && to_number(abs->items[i]->value, code) &&
        (code == ABS_MT_POSITION_X || code == ABS_X))
      return true;
  }
  return false;
}

namespace {

void read_ids(const std::string& path, const YamlNode* id, DeviceInfo& d) {
  if (!id->is_seq() || id->items.size() != 4)
    throw InputError(where(path, id->line), "id must be [bus, vendor, product, version]");
  std::uint16_t* ids[] = {&d.bustype, &d.vendor, &d.product, &d.version};
  const char* what[] = {"bus", "vendor", "product", "version"};
  for (int i = 0; i < 4; ++i) {
    const int v = number<int>(path, id->items[i].get(), id->line, what[i]);
    if (v < 0 || v > 0xffff) throw InputError(where(path, id->items[i]->line), std::string(what[i]) + " out of range");
    *ids[i] = static_cast<std::uint16_t>(v);
  }
}

void read_codes(const std::string& path, const YamlNode* codes, DeviceInfo& d) {
  for (std::size_t i = 0; i + 1 < codes->items.size(); i += 2) {
    const YamlNode* key = codes->items[i].get();
    const YamlNode* list = codes->items[i + 1].get();
    const int type = number<int>(path, key, codes->line, "event type");
    if (type < 0 || type > EV_MAX) throw InputError(where(path, key->line), "event type out of range");
    if (!list->is_seq()) throw InputError(where(path, list->line), "codes must be a list");
    auto& set = d.codes[type];
    for (auto& c : list->items) {
      const int code = number<int>(path, c.get(), list->line, "event code");
      if (auto why = event_code_problem(type, code); !why.empty()) throw InputError(where(path, c->line), why);
      set.insert(code);
    }
  }
}

void read_axes(const std::string& path, const YamlNode* abs, DeviceInfo& d) {
  if (!abs->is_map()) throw InputError(where(path, abs->line), "absinfo must be a map");
  for (std::size_t i = 0; i + 1 < abs->items.size(); i += 2) {
    const YamlNode* key = abs->items[i].get();
    const YamlNode* v = abs->items[i + 1].get();
    const int code = number<int>(path, key, abs->line, "axis code");
    if (code < 0 || code > ABS_MAX) throw InputError(where(path, key->line), "axis code out of range");
    if (!v->is_seq() || (v->items.size() != 5 && v->items.size() != 4))
      throw InputError(where(path, v->line), "absinfo must be [min, max, fuzz, flat, resolution]");
    auto field = [&](std::size_t k, const char* what) { return number<std::int32_t>(path, v->items[k].get(), v->line, what); };
    AbsAxis a;
    a.minimum = field(0, "minimum");
    a.maximum = field(1, "maximum");
    a.fuzz = field(2, "fuzz");
    a.flat = field(3, "flat");
    if (v->items.size() == 5) a.resolution = field(4, "resolution");
    if (a.maximum < a.minimum) throw InputError(where(path, v->line), "axis maximum below minimum");
    if (a.resolution < 0) throw InputError(where(path, v->line), "negative resolution");
    if (code == ABS_MT_SLOT && (a.minimum != 0 || a.maximum > 255))
      throw InputError(where(path, v->line), "absurd ABS_MT_SLOT range (slots must count from 0, at most 256)");
    d.abs[code] = a;
    d.codes[EV_ABS].insert(code);
  }
}

}  // namespace

DeviceInfo read_device(const std::string& path, const YamlNode* evdev, int device_line) {
  if (!evdev || !evdev->is_map()) throw InputError(where(path, device_line), "device has no evdev map");
  DeviceInfo d;
  if (const YamlNode* name = evdev->get("name"); name && name->is_scalar()) d.name = name->value;
  if (const YamlNode* id = evdev->get("id")) read_ids(path, id, d);
  const YamlNode* codes = evdev->get("codes");
  if (!codes || !codes->is_map()) throw InputError(where(path, evdev->line), "evdev section has no codes map");
  read_codes(path, codes, d);
  if (const YamlNode* abs = evdev->get("absinfo")) read_axes(path, abs, d);
  if (const YamlNode* props = evdev->get("properties")) {
    if (!props->is_seq()) throw InputError(where(path, props->line), "properties must be a list");
    for (auto& p : props->items) {
      const int prop = number<int>(path, p.get(), props->line, "property");
      if (prop >= 0 && prop <= INPUT_PROP_MAX) d.properties.insert(prop);
    }
  }
  return d;
}

}  // namespace fandeck::record_yaml
