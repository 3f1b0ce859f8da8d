#include "daemon/config.h"
#include "daemon/toml_depth.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <set>
#include <sstream>
#include <utility>

#include <toml++/toml.h>

#include "daemon/config_reader.h"

namespace fandeck {
namespace {

using namespace config_reader;

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void read_colour(Section& s, std::string_view key, std::array<std::uint8_t, 3>& out,
                 bool required) {
  std::string text;
  if (!s.string(key, text)) {
    if (required) throw Fault{s.line(), s.key_name(key) + ": missing (\"#rrggbb\")"};
    return;
  }
  bool ok = text.size() == 7 && text[0] == '#';
  std::array<std::uint8_t, 3> rgb{};
  for (int i = 0; ok && i < 3; ++i) {
    const int hi = hex_digit(text[1 + 2 * i]), lo = hex_digit(text[2 + 2 * i]);
    ok = hi >= 0 && lo >= 0;
    rgb[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  if (!ok) {
    throw Fault{s.line(key), s.key_name(key) + ": expected a colour \"#rrggbb\", got \"" +
                                 text.substr(0, 32) + "\""};
  }
  out = rgb;
}

void read_label(Section& s, std::string& out) {
  if (!s.string("label", out)) throw Fault{s.line(), s.key_name("label") + ": missing"};
  if (out.empty()) throw Fault{s.line("label"), s.key_name("label") + ": must not be empty"};
  if (out.size() > 80) throw Fault{s.line("label"), s.key_name("label") + ": longer than 80 bytes"};
  for (unsigned char c : out) {
    if (c < 0x20 || c == 0x7f) {
      throw Fault{s.line("label"), s.key_name("label") + ": control characters are not allowed"};
    }
  }
}

// An array of tables such as [[catalogue.category]]; each element is read by `read`.
template <class Entry, class Read>
std::vector<Entry> read_entries(Section& parent, std::string_view key, std::size_t min,
                                         std::size_t max, Read read) {
  const toml::node* n = parent.take(key);
  if (!n) return {};
  const toml::array* arr = n->as_array();
  if (!arr || (!arr->empty() && !arr->is_array_of_tables())) {
    parent.fail(*n, key, std::string("expected an array of tables ([[") + parent.key_name(key) +
                             "]]), got " + type_name(*n));
  }
  if (arr->size() < min || arr->size() > max) {
    parent.fail(*n, key, "needs " + std::to_string(min) + " to " + std::to_string(max) +
                             " entries, got " + std::to_string(arr->size()));
  }
  std::vector<Entry> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    Section s(*arr->get(i)->as_table(), parent.key_name(key) + "[" + std::to_string(i) + "]");
    out.push_back(read(s));
    s.finish();
  }
  return out;
}

void read_catalogue(Section& root, Catalogue& c) {
  const toml::table* t = root.table("catalogue");
  if (!t) return;
  Section s(*t, "catalogue");
  s.string("title", c.title);
  auto categories = read_entries<Category>(s, "category", 1, 64, [](Section& cat) {
    Category e;
    read_label(cat, e.label);
    read_colour(cat, "colour", e.rgb, true);
    e.subs = read_entries<Swatch>(cat, "sub", 0, 32, [](Section& sub) {
      Swatch child;
      read_label(sub, child.label);
      read_colour(sub, "colour", child.rgb, true);
      return child;
    });
    return e;
  });
  if (t->get("category")) c.categories = std::move(categories);
  s.finish();
}

void read_fan(Section& root, FanSettings& f) {
  const toml::table* t = root.table("fan");
  if (!t) return;
  Section s(*t, "fan");
  s.number("pivot_x", f.pivot_x, 0, 1);
  s.number("pivot_y", f.pivot_y, 0, 1);
  s.number("blade_length", f.blade_length, 0, 1, true);
  s.number("blade_width", f.blade_width, 0, 1, true);
  s.number("sub_blade_length", f.sub_blade_length, 0, 1, true);
  s.number("sub_blade_width", f.sub_blade_width, 0, 1, true);
  s.number("blade_length_px", f.blade_length_px, 0, 10000, true);
  s.number("blade_width_px", f.blade_width_px, 0, 10000, true);
  s.number("sub_blade_length_px", f.sub_blade_length_px, 0, 10000, true);
  s.number("sub_blade_width_px", f.sub_blade_width_px, 0, 10000, true);
  s.number("open_spacing_deg", f.open_spacing_deg, 0, 90, true);
  s.number("lock_stiffness", f.lock_stiffness, 0, 1);
  s.number("reorient_stiffness", f.reorient_stiffness, 0, 1);
  s.number("grid_stiffness", f.grid_stiffness, 0, 1);
  s.integer("grid_arrival_ms", f.grid_arrival_ms, 1, 60000);
  s.number("grid_spacing_px", f.grid_spacing_px, 0, 1000);
  s.integer("steps_per_second", f.steps_per_second, 30, 1000);
  s.integer("relaxation_iterations", f.relaxation_iterations, 1, 100);
  s.number("damping", f.damping, 0, 100);
  s.boolean("magic", f.magic);
  s.finish();
}

void read_gestures(Section& root, GestureSettings& g) {
  const toml::table* t = root.table("gestures");
  if (!t) return;
  Section s(*t, "gestures");
  s.number("touch_slop_mm", g.touch_slop_mm, 0, 100, true);
  s.number("double_tap_distance_mm", g.double_tap_distance_mm, 0, 200, true);
  s.integer("double_tap_interval_ms", g.double_tap_interval_ms, 1, 5000);
  s.integer("long_press_ms", g.long_press_ms, 1, 10000);
  s.number("flick_min_speed_mm_s", g.flick_min_speed_mm_s, 0, 100000, true);
  s.number("flick_max_speed_mm_s", g.flick_max_speed_mm_s, 0, 100000, true);
  if (g.flick_min_speed_mm_s >= g.flick_max_speed_mm_s) {
    const auto key = t->get("flick_max_speed_mm_s") ? "flick_max_speed_mm_s" : "flick_min_speed_mm_s";
    throw Fault{s.line(key), "gestures.flick_max_speed_mm_s must be greater than "
                             "gestures.flick_min_speed_mm_s"};
  }
  s.finish();
}

void read_display(Section& root, DisplaySettings& d) {
  const toml::table* t = root.table("display");
  if (!t) return;
  Section s(*t, "display");
  s.integer("width", d.width, 64, 16384);
  s.integer("height", d.height, 64, 16384);
  s.boolean("fullscreen", d.fullscreen);
  if (s.string("driver", d.driver)) {
    static const std::set<std::string, std::less<>> drivers{"",       "kmsdrm",    "wayland",
                                                            "x11",    "offscreen", "dummy"};
    if (!drivers.count(d.driver)) {
      throw Fault{s.line("driver"), "display.driver: expected one of \"\", \"kmsdrm\", "
                                    "\"wayland\", \"x11\", \"offscreen\", \"dummy\", got \"" +
                                        d.driver.substr(0, 32) + "\""};
    }
  }
  s.boolean("vsync", d.vsync);
  s.boolean("debug_overlay", d.debug_overlay);
  if (s.string("renderer", d.renderer) && d.renderer != "gpu" && d.renderer != "cpu" && d.renderer != "auto")
    throw Fault{s.line("renderer"), "display.renderer: expected \"gpu\", \"cpu\" or \"auto\", got \"" +
                                        d.renderer.substr(0, 32) + "\""};
  s.integer("rotation", d.rotation, 0, 270);
  if (d.rotation % 90 != 0)
    throw Fault{s.line("rotation"), "display.rotation: expected 0, 90, 180 or 270, got " + std::to_string(d.rotation)};
  s.finish();
}

void read_touch(Section& root, TouchSettings& ts) {
  const toml::table* t = root.table("touch");
  if (!t) return;
  Section s(*t, "touch");
  std::string backend;
  if (s.string("backend", backend)) {
    if (backend == "libinput") {
      ts.backend = TouchBackend::libinput;
    } else if (backend == "libevdev") {
      ts.backend = TouchBackend::libevdev;
    } else {
      throw Fault{s.line("backend"), "touch.backend: expected \"libinput\" or \"libevdev\", got \"" +
                                         backend.substr(0, 32) + "\""};
    }
  }
  if (s.string("seat", ts.seat) && ts.seat.empty()) {
    throw Fault{s.line("seat"), "touch.seat: must not be empty"};
  }
  if (s.string("device", ts.device) && !ts.device.empty() && ts.device[0] != '/') {
    throw Fault{s.line("device"), "touch.device: must be an absolute path"};
  }
  if (ts.backend == TouchBackend::libevdev && ts.device.empty()) {
    throw Fault{s.line("backend"), "touch.device: required when touch.backend = \"libevdev\""};
  }
  s.string("name_match", ts.name_match);
  read_matrix(s, "calibration", ts.calibration);
  s.finish();
}

void read_control(Section& root, ControlSettings& c) {
  const toml::table* t = root.table("control");
  if (!t) return;
  Section s(*t, "control");
  if (s.string("socket", c.socket)) {
    if (c.socket.empty() || c.socket[0] != '/') {
      throw Fault{s.line("socket"), "control.socket: must be an absolute path"};
    }
    if (c.socket.size() > 107) {  // sizeof(sockaddr_un::sun_path) - 1
      throw Fault{s.line("socket"), "control.socket: longer than 107 bytes"};
    }
  }
  s.finish();
}

}  // namespace

namespace config_reader {

void read_matrix(Section& s, std::string_view key, std::array<double, 6>& out) {
  const toml::node* n = s.take(key);
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr || arr->size() != 6) s.fail(*n, key, "expected 6 numbers [a, b, c, d, e, f]");
  std::array<double, 6> m{};
  for (std::size_t i = 0; i < 6; ++i) {
    const toml::node& e = *arr->get(i);
    if (e.is_integer()) {
      m[i] = static_cast<double>(e.as_integer()->get());
    } else if (e.is_floating_point() && std::isfinite(e.as_floating_point()->get())) {
      m[i] = e.as_floating_point()->get();
    } else {
      s.fail(*n, key, "expected 6 finite numbers [a, b, c, d, e, f]");
    }
  }
  // A singular matrix would map every touch onto a line or a point.
  if (std::abs(m[0] * m[4] - m[1] * m[3]) < 1e-9) s.fail(*n, key, "matrix is singular (a*e - b*d = 0)");
  out = m;
}

void read_catalogue_of(Section& parent, Catalogue& c) { read_catalogue(parent, c); }

}  // namespace config_reader

#ifndef FANDECK_CONFIG_FILE
#define FANDECK_CONFIG_FILE "/etc/fandeck/fandeck.toml"
#endif
const char* default_config_path() { return FANDECK_CONFIG_FILE; }

Config default_config() {
  Config c;
  c.catalogue = demo_catalogue();
  return c;
}

ConfigLoad parse_config(std::string_view text, const std::string& source_name) {
  auto located = [&](std::uint32_t line, const std::string& reason) {
    return ConfigLoad{std::nullopt, source_name + ":" + std::to_string(line) + ": " + reason};
  };
  if (const std::uint32_t line = toml_too_deep_line(text))
    return located(line, "nested deeper than " + std::to_string(max_toml_depth) + " levels (tables, dotted keys, arrays)");
  try {
    const toml::table doc = toml::parse(text, source_name);
    Config c = default_config();
    Section root(doc, "");
    read_catalogue(root, c.catalogue);
    read_fan(root, c.fan);
    read_gestures(root, c.gestures);
    read_display(root, c.display);
    read_touch(root, c.touch);
    read_control(root, c.control);
    read_kiosk(root, c.kiosk);
    read_tuio(root, c.tuio);
    read_tables(root, c);
    root.finish();
    return ConfigLoad{std::move(c), {}};
  } catch (const toml::parse_error& e) {
    return located(e.source().begin.line, std::string(e.description()));
  } catch (const Fault& f) {
    return located(f.line, f.reason);
  }
}

ConfigLoad load_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return ConfigLoad{std::nullopt, path + ": cannot open: " + std::strerror(errno)};
  constexpr std::size_t limit = 1 << 20;  // a fan deck's catalogue is a few KiB
  std::string text;
  text.resize(limit + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) return ConfigLoad{std::nullopt, path + ": cannot read"};
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > limit) return ConfigLoad{std::nullopt, path + ": larger than 1 MiB"};
  return parse_config(text, path);
}

std::string config_path_or_default(const std::string& path) {
  if (path.empty() && std::filesystem::exists(default_config_path())) return default_config_path();
  return path;
}

std::optional<Config> load_config_or_default(const std::string& path, std::ostream& err) {
  const std::string file = config_path_or_default(path);
  if (file.empty()) return default_config();
  ConfigLoad load = load_config(file);
  if (!load) err << load.error << '\n';
  return std::move(load.config);
}

LiveConfig::LiveConfig(std::string path, Config initial)
    : path_(std::move(path)), current_(std::move(initial)) {}

LiveConfig::Outcome LiveConfig::reload() {
  ConfigLoad loaded = load_config(path_);
  if (!loaded) return Outcome{false, loaded.error};
  current_ = std::move(*loaded.config);
  return Outcome{true, {}};
}

int config_check_command(const std::string& path, std::ostream& out, std::ostream& err) {
  const ConfigLoad loaded = load_config(path);
  if (!loaded) {
    err << loaded.error << '\n';
    return 1;
  }
  out << path << ": ok\n";
  return 0;
}

}  // namespace fandeck
