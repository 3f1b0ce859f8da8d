#include "daemon/yaml_tree.h"

#include <stdexcept>

namespace fandeck {

const YamlNode* YamlNode::get(std::string_view key) const {
  if (!is_map()) return nullptr;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2)
    if (items[i]->is_scalar() && items[i]->value == key) return items[i + 1].get();
  return nullptr;
}

bool YamlTreeBuilder::attach(std::shared_ptr<const YamlNode> n) {
  if (stack_.empty()) {
    root_ = std::move(n);
    return true;
  }
  stack_.back().first->items.push_back(std::move(n));
  return false;
}

bool YamlTreeBuilder::add(std::shared_ptr<YamlNode> n, YAML::anchor_t anchor) {
  if (++nodes_ > max_nodes_) throw std::length_error("more YAML nodes than a device description has");
  if (anchor) anchors_[anchor] = n;
  return attach(std::move(n));
}

bool YamlTreeBuilder::scalar(int line, YAML::anchor_t anchor, const std::string& value) {
  auto n = std::make_shared<YamlNode>();
  n->kind = YamlNode::Kind::scalar;
  n->value = value;
  n->line = line;
  return add(std::move(n), anchor);
}

bool YamlTreeBuilder::null(int line, YAML::anchor_t anchor) {
  auto n = std::make_shared<YamlNode>();
  n->line = line;
  return add(std::move(n), anchor);
}

bool YamlTreeBuilder::alias(int line, YAML::anchor_t anchor) {
  auto it = anchors_.find(anchor);
  if (it != anchors_.end()) return attach(it->second);
  return null(line, 0);  // anchored where no tree was kept: nothing we read
}

bool YamlTreeBuilder::start(YamlNode::Kind kind, int line, YAML::anchor_t anchor) {
  if (++nodes_ > max_nodes_) throw std::length_error("more YAML nodes than a device description has");
  auto n = std::make_shared<YamlNode>();
  n->kind = kind;
  n->line = line;
  stack_.emplace_back(std::move(n), anchor);
  return false;
}

bool YamlTreeBuilder::end() {
  if (stack_.empty()) return true;
  auto [n, anchor] = std::move(stack_.back());
  stack_.pop_back();
  if (anchor) anchors_[anchor] = n;  // anchored once complete: an alias inside itself sees null
  return attach(std::move(n));
}

}  // namespace fandeck
