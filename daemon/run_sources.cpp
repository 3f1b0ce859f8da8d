#include "daemon/run_sources.h"

#include <filesystem>
#include <ostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/metrics.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

constexpr std::int64_t retry_device_us = 1'000'000;

}  // namespace

std::unique_ptr<TouchSource> open_touch(const TouchSettings& t, std::ostream& log) {
  try {
    if (t.backend == TouchBackend::libevdev) {
      if (t.device.empty() || !std::filesystem::exists(t.device)) return nullptr;
      return std::make_unique<EvdevSource>(t.device);
    }
    return std::make_unique<LibinputSource>(t.seat);
  } catch (const std::exception& e) {
    log << "fandeck: touch input: " << e.what() << '\n';
    return nullptr;
  }
}

Sources::Sources(const Config& config, const std::vector<std::string>& recordings, std::ostream& log)
    : log_(log), route_(config) {
  if (recordings.empty()) add_feeds(config);
  for (const std::string& path : recordings) add_recording(path);
}

Sources::~Sources() = default;

void Sources::add_feeds(const Config& config) {
  const std::size_t n = route_.tables();
  for (std::size_t i = 0; i < n; ++i) {
    Feed f;
    f.table = i;
    f.settings = config.touch;
    const std::string own = i < config.tables.size() ? config.tables[i].device : "";
    if (!own.empty()) f.settings.device = own;  // libevdev: the table's node
    f.filtered = n > 1;
    f.touch = open(f);
    feeds_.push_back(std::move(f));
  }
}

void Sources::add_recording(const std::string& path) {
  try {
    Recording rec = read_recording(path);
    if (rec.damage) log_ << *rec.damage << " (playing the events before it)\n";
    const int table = route_.table_for({rec.device.name, path, ""});
    if (table < 0) {
      log_ << "fandeck: touchscreen " << rec.device.name << " (" << path << ") matches no [[table]]; ignored\n";
      return;
    }
    played_.push_back({static_cast<std::size_t>(table), decode_all(rec.device, rec.events)});
  } catch (const InputError& e) {
    log_ << e.what() << " (not played)\n";
  }
}

bool Sources::accepts(std::size_t table, const TouchscreenId& id) {
  const int t = route_.table_for(id);
  // Every libinput source sees every device: the first one says it once.
  if (t < 0 && table == 0 && said_ignored_.insert(id.node).second)
    log_ << "fandeck: touchscreen " << id.name << " (" << id.node << ") matches no [[table]]; ignored\n";
  return t == static_cast<int>(table);
}

std::string Sources::table_prefix(const Feed& f) const {
  return feeds_.size() > 1 ? "table " + std::to_string(f.table) + ": " : "";
}

// libinput queues the devices it found at start without making its fd
// readable: a new source's first read must not wait for a wake-up.
std::unique_ptr<TouchSource> Sources::open(Feed& f) {
  std::unique_ptr<TouchSource> touch = open_touch(f.settings, log_);
  f.unread = touch != nullptr;
  if (auto* seat = dynamic_cast<LibinputSource*>(touch.get()); seat && f.filtered) {
    const std::size_t table = f.table;
    seat->accept = [this, table](const TouchscreenId& id) { return accepts(table, id); };
  }
  return touch;
}

void Sources::retry(Feed& f, std::int64_t now) {
  if (f.touch && f.touch->connected()) return;
  if (now < f.next_retry_us) return;
  // libinput's seat stays open and reports hot-plugged devices itself; a
  // device node is opened again.
  if (!f.touch || f.settings.backend == TouchBackend::libevdev) f.touch = open(f);
  const bool connected = f.touch && f.touch->connected();
  if (!connected && !f.said_waiting && !f.unread) {
    log_ << "fandeck: " << table_prefix(f) << "no touchscreen yet; waiting for one to be plugged in\n";
    f.said_waiting = true;
  }
  f.next_retry_us = now + retry_device_us;
}

void Sources::watch(Schedule& schedule) {
  for (Feed& f : feeds_) {
    retry(f, schedule.now());
    const bool connected = f.touch && f.touch->connected();
    if (metrics_ && connected != f.was_connected) connected ? metrics_->touchscreen_added() : metrics_->touchscreen_removed();
    if (connected && !f.was_connected) {  // tests wait for this line before they touch
      log_ << "fandeck: " << table_prefix(f) << "touchscreen " << f.touch->describe() << '\n';
      f.said_waiting = false;
    }
    f.was_connected = connected;
    // A seat's descriptor also reports hot-plug; an unplugged node's only errors.
    const bool listening = f.touch && (connected || f.settings.backend == TouchBackend::libinput);
    f.slot = listening ? schedule.watch(f.touch->fd()) : -1;
    if (!connected) schedule.wake_by(f.unread ? schedule.now() : f.next_retry_us);
  }
  if (!played_.empty()) schedule.wake_by(schedule.now());
}

void Sources::play(std::int64_t now, Tables& tables, std::vector<std::int64_t>& oldest) {
  for (Played& p : played_) {
    if (p.frames.empty()) continue;
    const std::int64_t shift = now - p.frames.front().t_us;  // the first frame now, the rest after it
    for (TouchFrame f : p.frames) {
      f.t_us += shift;
      tables.feed(p.table, f);
    }
    if (p.table < oldest.size() && oldest[p.table] < 0) oldest[p.table] = now;
  }
  played_.clear();
}

std::vector<std::int64_t> Sources::dispatch(const Schedule& schedule, Tables& tables) {
  std::vector<std::int64_t> oldest(tables.size(), -1);
  play(schedule.now(), tables, oldest);
  for (Feed& f : feeds_) {
    if (!f.touch || (!schedule.ready(f.slot) && !f.unread)) continue;
    f.unread = false;
    frames_.clear();
    f.touch->read(frames_);
    for (const TouchFrame& frame : frames_) tables.feed(f.table, frame);
    // The oldest: latency counts from it.
    if (!frames_.empty() && f.table < oldest.size() && oldest[f.table] < 0) oldest[f.table] = frames_.front().t_us;
  }
  return oldest;
}

}  // namespace fandeck
