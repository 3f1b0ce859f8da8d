#include "daemon/touchscreen_route.h"

#include <libudev.h>
#include <sys/stat.h>

#include <filesystem>

namespace fandeck {

namespace {

// A node as the kernel names it: /dev/input/by-path/... and other links
// resolved, link by link (readlink; realpath allocates, and umockdev's
// wrapper of it hands back memory free() refuses).
std::string real_node(const std::string& node) {
  std::filesystem::path p(node);
  std::error_code ec;
  for (int hop = 0; hop < 40 && std::filesystem::is_symlink(p, ec); ++hop) {
    const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
    if (ec) break;
    p = (target.is_absolute() ? target : p.parent_path() / target).lexically_normal();
  }
  return p.lexically_normal().string();
}

}  // namespace

std::string udev_id_path(const std::string& node) {
  struct stat st {};
  if (node.empty() || ::stat(node.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) return {};
  udev* u = udev_new();
  if (!u) return {};
  std::string out;
  if (udev_device* d = udev_device_new_from_devnum(u, 'c', st.st_rdev)) {
    if (const char* v = udev_device_get_property_value(d, "ID_PATH")) out = v;
    udev_device_unref(d);
  }
  udev_unref(u);
  return out;
}

TouchscreenRoute::TouchscreenRoute(const Config& c) {
  if (c.tables.empty()) {
    tables_.push_back({});  // the default table: every touchscreen
    return;
  }
  for (const TableSettings& t : c.tables) tables_.push_back({t.name_match, t.device.empty() ? "" : real_node(t.device), t.id_path});
}

int TouchscreenRoute::table_for(const TouchscreenId& id) const {
  if (tables_.size() == 1) return 0;
  const std::string node = real_node(id.node);
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    const Match& m = tables_[i];
    if (!m.name_match.empty() && id.name.find(m.name_match) == std::string::npos) continue;
    if (!m.device.empty() && m.device != node) continue;
    if (!m.id_path.empty() && m.id_path != id.id_path) continue;
    return static_cast<int>(i);
  }
  return -1;
}

}  // namespace fandeck
