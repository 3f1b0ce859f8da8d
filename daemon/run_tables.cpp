#include "daemon/run_tables.h"

#include <ostream>

#include "daemon/metrics.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/run_schedule.h"
#include "daemon/settings.h"

namespace fandeck {

Tables::Tables(LiveConfig& config, int width, int height, int rotation, std::ostream& log)
    : config_(config), log_(log), width_(width), height_(height), rotation_(rotation),
      table_(std::make_unique<Table>(options(config.current()))), attract_(attract(config.current().kiosk)),
      tuio_(tuio(config.current().tuio)) {}

std::unique_ptr<TuioSender> Tables::tuio(const TuioSettings& t) const {
  if (t.target.empty()) return nullptr;
  try {
    return std::make_unique<TuioSender>(t.target);
  } catch (const std::exception& e) {
    log_ << "fandeck: tuio.target: " << e.what() << " (no TUIO)\n";
    return nullptr;
  }
}

std::unique_ptr<Attract> Tables::attract(const KioskSettings& k) const {
  std::vector<TouchFrame> loop;
  if (k.attract_after_s > 0) {
    const std::string path = k.attract_recording.empty() ? bundled_tour() : k.attract_recording;
    try {
      if (path.empty()) throw InputError("the bundled tour", "not installed");
      Recording rec = read_recording(path);
      loop = decode_all(rec.device, rec.events);
      if (rec.damage) log_ << *rec.damage << " (the attract loop plays what came before)\n";
    } catch (const InputError& e) {
      log_ << e.what() << " (no attract loop)\n";
    }
  }
  return std::make_unique<Attract>(AttractSettings{k.attract_after_s, k.blank_after_s}, std::move(loop), monotonic_us());
}

void Tables::advance_to(std::int64_t now_us) {
  attract_->advance(now_us, *table_);
  table_->advance_to(now_us);
}

void Tables::feed(const TouchFrame& frame) {
  if (metrics_)
    for (const Contact& c : frame.contacts)
      if (c.state == ContactState::down && !c.palm) metrics_->touch_down();
  TouchFrame kept = attract_->touch(frame, *table_);
  if (kept.contacts.empty() && !frame.contacts.empty()) return;  // it only woke the table
  table_->feed(kept);
  if (tuio_) tuio_->send(kept, [this](const Contact& c) { return table_->normalised(c.nx, c.ny); });
}

TableOptions Tables::options(const Config& config) const {
  Config c = config;
  if (rotation_ >= 0) c.display.rotation = rotation_;
  return table_options(c, width_, height_);
}

void Tables::watch(Schedule& schedule) const {
  if (auto d = table_->next_deadline()) schedule.wake_by(*d);
  if (auto d = attract_->next_deadline()) schedule.wake_by(*d);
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

void Tables::apply(const Config& config) {
  table_->reconfigure(options(config));
  attract_ = attract(config.kiosk);
  tuio_ = tuio(config.tuio);
}

}  // namespace fandeck
