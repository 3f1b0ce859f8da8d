// The [[table]] sections of fandeck.toml: one screen each, with its output,
// its touchscreen and, optionally, its own rotation, calibration and
// catalogue.
//
//   [[table]]
//   output = "HDMI-A-1"            # or an SDL display index: output = 1
//   rotation = 90                  # else [display] rotation
//   [table.touchscreen]
//   name_match = "ILITEK"          # and/or device = "/dev/input/by-path/...", id_path = "pci-..."
//   calibration = [1, 0, 0, 0, 1, 0]  # else [touch] calibration
//   [table.catalogue]              # else [catalogue]; same keys
#include "daemon/config_reader.h"

namespace fandeck::config_reader {

namespace {

constexpr std::size_t max_tables = 16;  // one GPU drives a handful of outputs; more is a typo

void read_output(Section& s, TableSettings& t) {
  const toml::node* n = s.take("output");
  if (!n) return;
  if (n->is_integer()) {
    const std::int64_t v = n->as_integer()->get();
    if (v < 0 || v > 63) s.fail(*n, "output", "a display index must be in [0, 63], got " + std::to_string(v));
    t.output_index = static_cast<int>(v);
    return;
  }
  if (!n->is_string()) s.fail(*n, "output", std::string("expected a connector name or a display index, got ") + type_name(*n));
  t.output = n->as_string()->get();
  if (t.output.empty() || t.output.size() > 64) s.fail(*n, "output", "a connector name has 1 to 64 bytes, such as \"HDMI-A-1\"");
}

void read_touchscreen(Section& table, TableSettings& t) {
  const toml::table* ts = table.table("touchscreen");
  if (!ts) return;
  Section s(*ts, table.key_name("touchscreen"));
  s.string("name_match", t.name_match);
  if (s.string("device", t.device) && (t.device.empty() || t.device[0] != '/'))
    throw Fault{s.line("device"), s.key_name("device") + ": must be an absolute path"};
  s.string("id_path", t.id_path);
  std::array<double, 6> m{};
  if (ts->get("calibration")) {
    read_matrix(s, "calibration", m);
    t.calibration = m;
  }
  s.finish();
}

TableSettings read_table(Section& s, const Config& c) {
  TableSettings t;
  read_output(s, t);
  if (s.take("rotation")) {
    int r = 0;
    s.integer("rotation", r, 0, 270);
    if (r % 90 != 0) throw Fault{s.line("rotation"), s.key_name("rotation") + ": expected 0, 90, 180 or 270, got " + std::to_string(r)};
    t.rotation = r;
  }
  read_touchscreen(s, t);
  if (s.take("catalogue")) {
    Catalogue own = c.catalogue;  // keys it leaves out are the file's [catalogue]
    read_catalogue_of(s, own);
    t.catalogue = std::move(own);
  }
  return t;
}

bool names_touchscreen(const TableSettings& t) { return !t.name_match.empty() || !t.device.empty() || !t.id_path.empty(); }

bool same_output(const TableSettings& a, const TableSettings& b) {
  return a.output == b.output && (!a.output.empty() || a.output_index == b.output_index);
}

bool same_touchscreen(const TableSettings& a, const TableSettings& b) {
  return a.name_match == b.name_match && a.device == b.device && a.id_path == b.id_path;
}

std::string output_text(const TableSettings& t) {
  return t.output.empty() ? "display " + std::to_string(t.output_index) : "\"" + t.output + "\"";
}

// What several tables need that one does not: each its own output and its
// own touchscreen, or a touch could land on the wrong fan.
void check_together(const std::vector<TableSettings>& tables, const std::vector<std::uint32_t>& lines,
                    const std::vector<bool>& has_output, const Config& c) {
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string name = "table[" + std::to_string(i) + "]";
    if (tables.size() > 1 && !has_output[i]) throw Fault{lines[i], name + ".output: required when there are several tables"};
    if (tables.size() > 1 && !names_touchscreen(tables[i]))
      throw Fault{lines[i], name + ".touchscreen: required when there are several tables (name_match, device or id_path)"};
    if (tables.size() > 1 && c.touch.backend == TouchBackend::libevdev && tables[i].device.empty())
      throw Fault{lines[i], name + ".touchscreen.device: required with touch.backend = \"libevdev\""};
    for (std::size_t j = 0; j < i; ++j) {
      if (same_output(tables[i], tables[j]))
        throw Fault{lines[i], name + ".output: " + output_text(tables[i]) + " is already table[" + std::to_string(j) + "]'s"};
      if (same_touchscreen(tables[i], tables[j]))
        throw Fault{lines[i], name + ".touchscreen: the same as table[" + std::to_string(j) + "]'s"};
    }
  }
}

}  // namespace

void read_tables(Section& root, Config& c) {
  const toml::node* n = root.take("table");
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr || arr->empty() || !arr->is_array_of_tables())
    root.fail(*n, "table", std::string("expected [[table]] sections, got ") + type_name(*n));
  if (arr->size() > max_tables)
    root.fail(*n, "table", "at most " + std::to_string(max_tables) + " tables, got " + std::to_string(arr->size()));
  std::vector<std::uint32_t> lines;
  std::vector<bool> has_output;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table& t = *arr->get(i)->as_table();
    Section s(t, "table[" + std::to_string(i) + "]");
    c.tables.push_back(read_table(s, c));
    s.finish();
    lines.push_back(s.line());
    has_output.push_back(t.get("output") != nullptr);
  }
  check_together(c.tables, lines, has_output, c);
}

}  // namespace fandeck::config_reader
