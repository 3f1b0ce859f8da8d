// The TOML reader's pieces shared by the files that read config sections
// (config.cpp, config_kiosk.cpp, config_tables.cpp): a Section remembers which keys it read so
// unknown keys are errors, and a Fault carries `line: reason` out.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <toml++/toml.h>

#include "daemon/config.h"

namespace fandeck::config_reader {

// A user's mistake, thrown from deep in the reader and caught once.
struct Fault {
  std::uint32_t line = 0;
  std::string reason;
};

inline std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

inline std::uint32_t line_of(const toml::node& n) { return n.source().begin.line; }

// Reads the keys of one table and remembers which it read, so finish() can
// turn every other key into an "unknown key" error: typos must not pass.
class Section {
 public:
  Section(const toml::table& table, std::string name) : t_(table), name_(std::move(name)) {}

  std::string key_name(std::string_view key) const {
    return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
  }

  const toml::node* take(std::string_view key) {
    known_.emplace(key);
    return t_.get(key);
  }

  std::uint32_t line() const { return line_of(t_); }
  std::uint32_t line(std::string_view key) const {
    const toml::node* n = t_.get(key);
    return n ? line_of(*n) : line();
  }

  [[noreturn]] void fail(const toml::node& n, std::string_view key, const std::string& what) const {
    throw Fault{line_of(n), key_name(key) + ": " + what};
  }

  void number(std::string_view key, double& out, double lo, double hi, bool lo_open = false,
              bool hi_open = false) {
    const toml::node* n = take(key);
    if (!n) return;
    std::optional<double> v;
    if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
    if (n->is_floating_point()) v = n->as_floating_point()->get();
    if (!v) fail(*n, key, std::string("expected a number, got ") + type_name(*n));
    const bool below = lo_open ? !(*v > lo) : !(*v >= lo);
    const bool above = hi_open ? !(*v < hi) : !(*v <= hi);
    if (!std::isfinite(*v) || below || above) {
      fail(*n, key,
           std::string("must be in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
               format_number(hi) + (hi_open ? ")" : "]") + ", got " + format_number(*v));
    }
    out = *v;
  }

  void integer(std::string_view key, int& out, int lo, int hi) {
    const toml::node* n = take(key);
    if (!n) return;
    if (!n->is_integer()) fail(*n, key, std::string("expected an integer, got ") + type_name(*n));
    const std::int64_t v = n->as_integer()->get();
    if (v < lo || v > hi) {
      fail(*n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                        std::to_string(v));
    }
    out = static_cast<int>(v);
  }

  void boolean(std::string_view key, bool& out) {
    const toml::node* n = take(key);
    if (!n) return;
    if (!n->is_boolean()) fail(*n, key, std::string("expected true or false, got ") + type_name(*n));
    out = n->as_boolean()->get();
  }

  // Returns whether the key was present.
  bool string(std::string_view key, std::string& out) {
    const toml::node* n = take(key);
    if (!n) return false;
    if (!n->is_string()) fail(*n, key, std::string("expected a string, got ") + type_name(*n));
    out = n->as_string()->get();
    return true;
  }

  const toml::table* table(std::string_view key) {
    const toml::node* n = take(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(*n, key, std::string("expected a table, got ") + type_name(*n));
    return n->as_table();
  }

  // Unknown keys are errors; the earliest in the file is reported.
  void finish() const {
    const toml::key* first = nullptr;
    for (auto&& [k, v] : t_) {
      (void)v;
      if (known_.count(std::string(k.str()))) continue;
      if (!first || k.source().begin.line < first->source().begin.line) first = &k;
    }
    if (first) {
      std::uint32_t line = first->source().begin.line;
      const toml::node& value = *t_.get(first->str());
      if (line == 0) line = line_of(value);
      if (value.is_table()) throw Fault{line, "unknown section [" + key_name(first->str()) + "]"};
      throw Fault{line, "unknown key '" + key_name(first->str()) + "'"};
    }
  }

 private:
  const toml::table& t_;
  std::string name_;
  std::set<std::string, std::less<>> known_;
};

// A calibration matrix [a, b, c, d, e, f] at `key`, when present (config.cpp).
void read_matrix(Section& s, std::string_view key, std::array<double, 6>& out);
// A [catalogue] table under `parent`, over what `c` holds (config.cpp).
void read_catalogue_of(Section& parent, Catalogue& c);

// The [[table]] sections, after [display], [touch] and [catalogue] (config_tables.cpp).
void read_tables(Section& root, Config& c);

// The kiosk's own sections (config_kiosk.cpp).
void read_kiosk(Section& root, KioskSettings& k);
void read_tuio(Section& root, TuioSettings& t);

}  // namespace fandeck::config_reader
