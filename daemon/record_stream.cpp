#include "daemon/record_stream.h"

#include <linux/input.h>

#include <algorithm>
#include <stdexcept>

#include <yaml-cpp/mark.h>

#include "daemon/libinput_record_device.h"

namespace fandeck {

using record_yaml::to_number;
using record_yaml::where;

namespace {
constexpr std::size_t max_description_nodes = 1 << 16;  // a keyboard's description has ~600
int line_of(const YAML::Mark& m) { return m.line + 1; }
}  // namespace

RecordStream::RecordStream(std::string path, std::size_t max_events)
    : path_(std::move(path)), max_events_(max_events) {}

void RecordStream::OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) { node(Node::null, line_of(mark), anchor); }
void RecordStream::OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) { node(Node::alias, line_of(mark), anchor); }
void RecordStream::OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                            const std::string& value) {
  node(Node::scalar, line_of(mark), anchor, value);
}
void RecordStream::OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                                   YAML::EmitterStyle::value) {
  node(Node::seq, line_of(mark), anchor);
}
void RecordStream::OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                              YAML::EmitterStyle::value) {
  node(Node::map, line_of(mark), anchor);
}

void RecordStream::tree_event(Node kind, int line, YAML::anchor_t anchor, const std::string& v) {
  bool done = false;
  try {
    switch (kind) {
      case Node::scalar: done = tree_->scalar(line, anchor, v); break;
      case Node::null: done = tree_->null(line, anchor); break;
      case Node::alias: done = tree_->alias(line, anchor); break;
      case Node::seq: done = tree_->start(YamlNode::Kind::seq, line, anchor); break;
      case Node::map: done = tree_->start(YamlNode::Kind::map, line, anchor); break;
    }
  } catch (const std::length_error&) {
    throw InputError(where(path_, line), "device description too large");
  }
  if (done) {
    current_.evdev = tree_->root();
    tree_.reset();
  }
}

// Every node event: into the tree being built, past a skipped node, as a
// map key, or as a value where the enclosing node says.
void RecordStream::node(Node kind, int line, YAML::anchor_t anchor, const std::string& v) {
  last_line_ = line;
  if (tree_) return tree_event(kind, line, anchor, v);
  const bool container = kind == Node::seq || kind == Node::map;
  if (skip_depth_ > 0) {
    if (container) ++skip_depth_;
    return;
  }
  if (!stack_.empty() && stack_.back().map && stack_.back().want_key) {
    Frame& f = stack_.back();
    f.want_key = false;
    f.key = kind == Node::scalar ? v : std::string();
    if (container) skip_depth_ = 1;  // a complex key: nothing we read
    return;
  }
  if (!stack_.empty() && stack_.back().map) stack_.back().want_key = true;
  value(kind, line, anchor, v);
}

void RecordStream::value(Node kind, int line, YAML::anchor_t anchor, const std::string& v) {
  const bool container = kind == Node::seq || kind == Node::map;
  if (stack_.empty()) {
    if (kind != Node::map) throw InputError(path_ + ":1", "not a libinput recording (expected a YAML map)");
    saw_root_ = true;
    return push(Role::root, true, line, anchor);
  }
  const Frame& top = stack_.back();
  switch (top.role) {
    case Role::root: return root_value(top.key, kind, line, v);
    case Role::devices:
      current_ = Device{};
      current_.line = line;
      in_device_ = true;
      ++devices_;
      if (kind == Node::map) return push(Role::device, true, line, anchor);
      current_.is_map = false;
      if (container) skip_depth_ = 1;
      return end_device();
    case Role::device: return device_value(top.key, kind, line, anchor);
    case Role::event:
      if (kind == Node::scalar && nfields_ < 5) {
        fields_[nfields_] = v;
        field_lines_[nfields_] = line;
      } else {
        bad_event_ = true;
      }
      ++nfields_;
      if (container) skip_depth_ = 1;
      return;
    default: return events_value(top.role, top.key, kind, line, anchor);
  }
}

void RecordStream::root_value(const std::string& key, Node kind, int line, const std::string& v) {
  if (key == "version") {
    if (kind != Node::scalar) throw InputError(where(path_, line), "version must be a number");
    int version = 0;
    if (!to_number(v, version)) throw InputError(where(path_, line), "version '" + v + "' is not a valid number");
    if (version != 1) throw InputError(where(path_, line), "unsupported libinput record version " + std::to_string(version));
    saw_version_ = true;
  } else if (key == "devices" && kind == Node::seq) {
    return push(Role::devices, false, line, 0);
  } else if (key == "devices") {
    throw InputError(path_ + ":1", "no devices in the recording");
  }
  if (kind == Node::seq || kind == Node::map) skip_depth_ = 1;
}

void RecordStream::device_value(const std::string& key, Node kind, int line, YAML::anchor_t anchor) {
  if (key == "evdev") {
    tree_ = std::make_unique<YamlTreeBuilder>(anchors_, max_description_nodes);
    return tree_event(kind, line, anchor, {});
  }
  if (key == "events" && kind == Node::seq) return push(Role::events, false, line, anchor);
  if (key == "events" && kind != Node::null) current_.fatal = std::make_pair(line, std::string("events must be a list"));
  if (kind == Node::seq || kind == Node::map) skip_depth_ = 1;
}

// Inside a device's events: blocks, their evdev lists, and the events.
void RecordStream::events_value(Role role, const std::string& key, Node kind, int line, YAML::anchor_t anchor) {
  const bool container = kind == Node::seq || kind == Node::map;
  if (kind == Node::alias && (role != Role::block || key == "evdev")) return replay(line, anchor);
  switch (role) {
    case Role::events:
      if (kind == Node::map) return push(Role::block, true, line, anchor);
      break;  // libinput: / hid: blocks or anything else: no evdev events
    case Role::block:
      if (key != "evdev") break;
      if (kind == Node::seq) return push(Role::evdev, false, line, anchor);
      damage(line, "evdev events must be a list");
      break;
    case Role::evdev:
      if (kind == Node::seq) {
        nfields_ = 0;
        bad_event_ = false;
        return push(Role::event, false, line, anchor);
      }
      damage(line, "event must be [sec, usec, type, code, value]");
      break;
    default: break;
  }
  if (container) skip_depth_ = 1;
}

void RecordStream::push(Role role, bool map, int line, YAML::anchor_t anchor) {
  Frame f{role, map, line, 0, 0, true, {}};
  f.anchor = anchor;
  f.first_event = in_device_ ? current_.events.size() : 0;
  stack_.push_back(std::move(f));
}

void RecordStream::close() {
  if (tree_) return tree_event_end();
  if (skip_depth_ > 0) {
    --skip_depth_;
    return;
  }
  if (stack_.empty()) return;
  const Frame f = std::move(stack_.back());
  stack_.pop_back();
  if (f.role == Role::event) add_event(f.line);
  if (f.role == Role::device) return end_device();
  if (f.anchor && in_device_ && f.role != Role::root && f.role != Role::devices)
    event_anchors_[f.anchor] = EventRange{devices_, f.first_event, current_.events.size()};
}

void RecordStream::tree_event_end() {
  bool done = tree_->end();
  if (done) {
    current_.evdev = tree_->root();
    tree_.reset();
  }
}

// The first device, unless a later one is the first touch device
// (`libinput record --all`).
void RecordStream::end_device() {
  in_device_ = false;
  const bool touch = current_.is_map && record_yaml::is_touch(current_.evdev.get());
  if (!have_chosen_ || (!chosen_touch_ && touch)) {
    chosen_ = std::move(current_);
    chosen_touch_ = touch;
    have_chosen_ = true;
  }
  current_ = Device{};
}

void RecordStream::append(const RawEvent& e, long long us, int line) {
  Device& d = current_;
  if (!d.have_t0) {
    d.have_t0 = true;
    d.t0 = d.last = us;
  }
  us = std::max(us, d.last);  // time never runs backwards (see evemu.cpp)
  d.last = us;
  d.last_line = line;
  d.events.push_back({us - d.t0, e.type, e.code, e.value});
}

void RecordStream::add_event(int line) {
  if (!collecting()) return;
  if (current_.events.size() >= max_events_) return damage(line, "more events than the file can hold (YAML aliases?)");
  if (bad_event_ || nfields_ != 5) return damage(line, "event must be [sec, usec, type, code, value]");
  long long n[5];
  const char* what[] = {"seconds", "microseconds", "event type", "event code", "event value"};
  for (int i = 0; i < 5; ++i) {
    if (!to_number(fields_[i], n[i]))
      return damage(field_lines_[i], std::string(what[i]) + " '" + fields_[i] + "' is not a valid number");
  }
  if (n[0] < 0 || n[0] > 4'000'000'000LL || n[1] < 0 || n[1] > 999'999) return damage(line, "timestamp out of range");
  if (n[4] < INT32_MIN || n[4] > INT32_MAX) return damage(field_lines_[4], "event value '" + fields_[4] + "' is not a valid number");
  if (n[2] < 0 || n[2] > EV_MAX) return damage(line, "event type " + fields_[2] + " out of range");
  const int type = static_cast<int>(n[2]), code = static_cast<int>(std::clamp(n[3], -1LL, 0xffffLL));
  if (auto why = event_code_problem(type, code); !why.empty()) return damage(line, why);
  append({0, static_cast<std::uint16_t>(type), static_cast<std::uint16_t>(code), static_cast<std::int32_t>(n[4])},
         n[0] * 1'000'000 + n[1], line);
}

// An alias among the events repeats the events of the node it names.
void RecordStream::replay(int line, YAML::anchor_t anchor) {
  auto it = event_anchors_.find(anchor);
  if (!collecting() || it == event_anchors_.end() || it->second.device != devices_) return;
  for (std::size_t i = it->second.first; i < it->second.end && collecting(); ++i) {
    if (current_.events.size() >= max_events_) return damage(line, "more events than the file can hold (YAML aliases?)");
    const RawEvent e = current_.events[i];
    append(e, e.t_us + current_.t0, line);
  }
}

Recording RecordStream::finish(const std::optional<Broken>& broken) {
  if (broken) {
    const std::string where_broken = where(path_, broken->line);
    tree_.reset();  // a description cut short is no description
    if (in_device_) end_device();
    if (!saw_version_ || !have_chosen_ || chosen_.events.empty() || !chosen_.is_map || chosen_.fatal)
      throw InputError(where_broken, broken->reason);
    if (!chosen_.damage) chosen_.damage = where_broken + ": " + broken->reason;
  } else {
    if (!saw_root_) throw InputError(path_ + ":1", "not a libinput recording (expected a YAML map)");
    if (!saw_version_) throw InputError(path_ + ":1", "no 'version' key: not a libinput recording");
    if (!have_chosen_) throw InputError(path_ + ":1", "no devices in the recording");
    if (!chosen_.is_map) throw InputError(where(path_, chosen_.line), "device entry must be a map");
    if (chosen_.fatal) throw InputError(where(path_, chosen_.fatal->first), chosen_.fatal->second);
  }
  Recording rec;
  rec.path = path_;
  rec.format = RecordingFormat::libinput_record;
  rec.parse_passes = 1;
  try {
    rec.device = record_yaml::read_device(path_, chosen_.evdev.get(), chosen_.line);
  } catch (const InputError&) {
    if (broken) throw InputError(where(path_, broken->line), broken->reason);
    throw;
  }
  rec.events = std::move(chosen_.events);
  rec.damage = std::move(chosen_.damage);
  const bool framed = rec.events.empty() || (rec.events.back().type == EV_SYN && rec.events.back().code == SYN_REPORT);
  if (!rec.damage && !framed)
    rec.damage = where(path_, chosen_.last_line) + ": ends inside a frame (no SYN_REPORT after it)";
  return rec;
}

}  // namespace fandeck
