// The `libinput record` reader's parser events handler (yaml-cpp's
// YAML::EventHandler): picks the touch device, builds its description as a
// small tree and appends its events as they arrive.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "daemon/recording.h"
#include "daemon/yaml_tree.h"

namespace fandeck {

class RecordStream : public YAML::EventHandler {
 public:
  struct Broken {  // a YAML syntax error: where and what
    int line;
    std::string reason;
  };

  RecordStream(std::string path, std::size_t max_events);

  // The recording, once the parser has stopped (`broken`: why it stopped
  // early). Throws InputError where nothing usable was read.
  Recording finish(const std::optional<Broken>& broken);

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override;
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override;
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override;
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override;
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override;
  void OnMapEnd() override { close(); }

 private:
  enum class Role { root, devices, device, events, block, evdev, event };
  enum class Node { scalar, null, alias, seq, map };
  struct Frame {
    Role role;
    bool map;
    int line;
    YAML::anchor_t anchor = 0;
    std::size_t first_event = 0;  // events appended from here on belong to this node
    bool want_key = true;
    std::string key;
  };
  struct Device {
    int line = 0;
    bool is_map = true;
    std::shared_ptr<const YamlNode> evdev;
    std::vector<RawEvent> events;
    std::optional<std::string> damage;  // "path:line: reason" where its events stopped
    std::optional<std::pair<int, std::string>> fatal;  // its events list is no list
    bool have_t0 = false;
    long long t0 = 0, last = 0;
    int last_line = 0;
  };
  struct EventRange {
    int device;
    std::size_t first, end;
  };

  void node(Node kind, int line, YAML::anchor_t anchor, const std::string& value = {});
  void value(Node kind, int line, YAML::anchor_t anchor, const std::string& v);
  void root_value(const std::string& key, Node kind, int line, const std::string& v);
  void device_value(const std::string& key, Node kind, int line, YAML::anchor_t anchor);
  void events_value(Role role, const std::string& key, Node kind, int line, YAML::anchor_t anchor);
  void push(Role role, bool map, int line, YAML::anchor_t anchor);
  void close();
  void tree_event(Node kind, int line, YAML::anchor_t anchor, const std::string& v);
  void tree_event_end();
  void end_device();
  void add_event(int line);
  void append(const RawEvent& e, long long us, int line);
  void replay(int line, YAML::anchor_t anchor);
  bool collecting() const { return in_device_ && !current_.damage && !current_.fatal; }
  void damage(int line, const std::string& why) {
    if (collecting()) current_.damage = path_ + ":" + std::to_string(line) + ": " + why;
  }

  std::string path_;
  std::size_t max_events_;
  std::vector<Frame> stack_;
  int skip_depth_ = 0;           // > 0: inside a node nobody reads
  std::unique_ptr<YamlTreeBuilder> tree_;  // building the current device's description
  YamlAnchors anchors_;
  std::map<YAML::anchor_t, EventRange> event_anchors_;
  bool saw_root_ = false, saw_version_ = false;
  int devices_ = 0;
  bool in_device_ = false;
  Device current_, chosen_;
  bool have_chosen_ = false, chosen_touch_ = false;
  std::string fields_[5];
  int field_lines_[5] = {};
  int nfields_ = 0;
  bool bad_event_ = false;
  int last_line_ = 1;
};

}  // namespace fandeck
