#include "daemon/run_tables.h"

#include <ostream>

#include "daemon/run_schedule.h"
#include "daemon/settings.h"

namespace fandeck {

Tables::Tables(LiveConfig& config, int width, int height, std::ostream& log)
    : config_(config), log_(log), width_(width), height_(height),
      table_(std::make_unique<Table>(table_options(config.current(), width, height))) {}

void Tables::watch(Schedule& schedule) const {
  if (auto d = table_->next_deadline()) schedule.wake_by(*d);
}

void Tables::resize(int width, int height) {
  width_ = width;
  height_ = height;
  table_->resize(width, height);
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

void Tables::apply(const Config& config) { table_->reconfigure(table_options(config, width_, height_)); }

}  // namespace fandeck
