// A small YAML tree with line numbers, built from yaml-cpp parser events:
// the `libinput record` reader builds one for each device description (a
// few KiB) and streams the events, which are most of the file, past it.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/anchor.h>

namespace fandeck {

struct YamlNode {
  enum class Kind { null, scalar, seq, map };
  Kind kind = Kind::null;
  std::string value;  // scalar
  int line = 0;       // 1-based
  std::vector<std::shared_ptr<const YamlNode>> items;  // seq; map: key, value, key, value, ...

  bool is_scalar() const { return kind == Kind::scalar; }
  bool is_seq() const { return kind == Kind::seq; }
  bool is_map() const { return kind == Kind::map; }
  // Map lookup by scalar key; nullptr if absent or not a map.
  const YamlNode* get(std::string_view key) const;
};

using YamlAnchors = std::map<YAML::anchor_t, std::shared_ptr<const YamlNode>>;

// Builds one node from a balanced run of parser events. Aliases share the
// anchored node (no copies), and `max_nodes` bounds what one tree may hold.
class YamlTreeBuilder {
 public:
  YamlTreeBuilder(YamlAnchors& anchors, std::size_t max_nodes) : anchors_(anchors), max_nodes_(max_nodes) {}
  // Each returns false while the tree is incomplete; throws std::length_error past max_nodes.
  bool scalar(int line, YAML::anchor_t anchor, const std::string& value);
  bool null(int line, YAML::anchor_t anchor);
  bool alias(int line, YAML::anchor_t anchor);
  bool start(YamlNode::Kind kind, int line, YAML::anchor_t anchor);
  bool end();
  std::shared_ptr<const YamlNode> root() const { return root_; }
  bool open() const { return !stack_.empty(); }

 private:
  bool add(std::shared_ptr<YamlNode> n, YAML::anchor_t anchor);
  bool attach(std::shared_ptr<const YamlNode> n);

  YamlAnchors& anchors_;
  std::size_t max_nodes_, nodes_ = 0;
  std::vector<std::pair<std::shared_ptr<YamlNode>, YAML::anchor_t>> stack_;
  std::shared_ptr<const YamlNode> root_;
};

}  // namespace fandeck
