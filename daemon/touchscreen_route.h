// Which table a touchscreen belongs to ([[table]] touchscreen): every touch
// source is bound to one table, so a touch on one panel never reaches
// another table's fan.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "daemon/config.h"
#include "daemon/touch_source.h"

namespace fandeck {

// The udev ID_PATH of an input node ("" when udev does not know it).
std::string udev_id_path(const std::string& node);

class TouchscreenRoute {
 public:
  explicit TouchscreenRoute(const Config& config);
  std::size_t tables() const { return tables_.size(); }
  // The first table whose touchscreen criteria all hold. With a single
  // table every touchscreen is its own; with several, one that matches
  // none is ignored: -1.
  int table_for(const TouchscreenId& id) const;

 private:
  struct Match {
    std::string name_match, device, id_path;
  };
  std::vector<Match> tables_;
};

}  // namespace fandeck
