#include "daemon/run_tables.h"

#include <algorithm>
#include <ostream>

#include "daemon/metrics.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/run_schedule.h"
#include "daemon/settings.h"

namespace fandeck {

std::size_t table_count(const Config& c) { return std::max<std::size_t>(1, c.tables.size()); }

Config table_config(const Config& config, std::size_t i) {
  Config c = config;
  if (i >= config.tables.size()) return c;
  const TableSettings& t = config.tables[i];
  if (t.rotation) c.display.rotation = *t.rotation;
  if (t.calibration) c.touch.calibration = *t.calibration;
  if (t.catalogue) c.catalogue = *t.catalogue;
  return c;
}

Tables::Tables(LiveConfig& config, const std::vector<Size>& outputs, int rotation, std::ostream& log)
    : config_(config), log_(log), rotation_(rotation) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    slots_.push_back(Slot{outputs[i], nullptr, nullptr, nullptr});
    configure(i, table_config(config.current(), i));
  }
}

std::unique_ptr<TuioSender> Tables::tuio(const TuioSettings& t, std::size_t table) const {
  if (t.target.empty()) return nullptr;
  try {
    return std::make_unique<TuioSender>(t.target, static_cast<int>(table));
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
  for (Slot& s : slots_) {
    s.attract->advance(now_us, *s.table);
    s.table->advance_to(now_us);
  }
}

void Tables::feed(std::size_t i, const TouchFrame& frame) {
  if (i >= slots_.size()) return;
  Slot& s = slots_[i];
  if (metrics_)
    for (const Contact& c : frame.contacts)
      if (c.state == ContactState::down && !c.palm) metrics_->touch_down();
  TouchFrame kept = s.attract->touch(frame, *s.table);
  if (kept.contacts.empty() && !frame.contacts.empty()) return;  // it only woke the table
  s.table->feed(kept);
  if (s.tuio) s.tuio->send(kept, [&s](const Contact& c) { return s.table->normalised(c.nx, c.ny); });
}

TableOptions Tables::options(const Config& config, Size output) const {
  Config c = config;
  if (rotation_ >= 0) c.display.rotation = rotation_;
  return table_options(c, output.width, output.height);
}

void Tables::watch(Schedule& schedule) const {
  for (const Slot& s : slots_) {
    if (auto d = s.table->next_deadline()) schedule.wake_by(*d);
    if (auto d = s.attract->next_deadline()) schedule.wake_by(*d);
  }
}

void Tables::resize(std::size_t i, int width, int height) {
  if (i >= slots_.size()) return;
  Slot& s = slots_[i];
  s.output = {width, height};
  const Rotation r = s.table->options().rotation;
  s.table->resize(r.logical_width(width, height), r.logical_height(width, height));
}

void Tables::on_gesture(std::function<void(std::size_t, const Gesture&)> f) {
  for (std::size_t i = 0; i < slots_.size(); ++i)
    slots_[i].table->on_gesture = [f, i](const Gesture& g) { f(i, g); };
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
  // The screens were opened at start: a reload re-configures the tables it
  // finds there, in order, and says what only a restart can change.
  if (table_count(config) != slots_.size())
    log_ << "fandeck: the reloaded configuration has " << table_count(config) << " table(s) for " << slots_.size()
         << " open screen(s); outputs and touchscreens change on restart\n";
  const std::size_t n = std::min(slots_.size(), table_count(config));
  for (std::size_t i = 0; i < n; ++i) configure(i, table_config(config, i));
}

void Tables::configure(std::size_t i, const Config& config) {
  Slot& s = slots_[i];
  if (s.table) {
    // A reload ends a pass of the attract loop as leaving it does: home,
    // no recorded finger left on a fan the reload would otherwise keep.
    if (s.attract && s.attract->mode() == Mode::attract) s.table->go_home();
    s.table->reconfigure(options(config, s.output));  // keeps its on_gesture
  } else {
    s.table = std::make_unique<Table>(options(config, s.output));
  }
  s.attract = attract(config.kiosk);
  s.tuio = tuio(config.tuio, i);
}

}  // namespace fandeck
