#include "daemon/run_tables.h"

#include <ostream>

#include "daemon/run_schedule.h"
#include "daemon/settings.h"

namespace fandeck {

Tables::Tables(LiveConfig& config, int width, int height, int rotation, std::ostream& log)
    : config_(config), log_(log), width_(width), height_(height), rotation_(rotation),
      table_(std::make_unique<Table>(options(config.current()))) {}

TableOptions Tables::options(const Config& config) const {
  Config c = config;
  if (rotation_ >= 0) c.display.rotation = rotation_;
  return table_options(c, width_, height_);
}

void Tables::watch(Schedule& schedule) const {
  if (auto d = table_->next_deadline()) schedule.wake_by(*d);
}

void Tables::resize(int width, int height) {
  width_ = width;
  height_ = height;
  const Rotation r = table_->options().rotation;
  table_->resize(r.logical_width(width, height), r.logical_height(width, height));
}

std::string Tables::reload() {
  auto r = config_.reload();
  if (!r.applied) {
    log_ << r.error << " (keeping the running configuration)\n";
    return r.error;
  }
  apply(config_.current());
  log_ << "fandeck: configuration reloaded from " << config_.path() << '\n';
  return {};
}

void Tables::apply(const Config& config) { table_->reconfigure(options(config)); }

}  // namespace fandeck
