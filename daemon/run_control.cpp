#include "daemon/run_control.h"

#include <signal.h>

#include <ostream>

#include "daemon/gesture_json.h"
#include "daemon/run_display.h"
#include "daemon/run_schedule.h"
#include "daemon/run_tables.h"
#include "daemon/snapshot_json.h"

namespace fandeck {

namespace {

// The control socket's commands, executed on the tables and the screen.
class Commands : public ControlHandler {
 public:
  Commands(Tables& tables, Display& display, Metrics& metrics)
      : tables_(tables), display_(display), metrics_(metrics) {}

  nlohmann::json handle(const ControlCommand& c) override {
    if (c.table < 0 || static_cast<std::size_t>(c.table) >= tables_.size()) return refuse("no table " + std::to_string(c.table));
    const std::size_t i = static_cast<std::size_t>(c.table);
    Table& table = tables_.table(i);
    Fan& fan = table.fan();
    const std::int64_t t = table.fan_now_us();
    if (c.verb == ControlCommand::Verb::state) return state(i);  // a question changes nothing: no frame for it
    display_.invalidate();  // a command may act on the fan: draw and step again
    table.poke();
    const Part cover{Part::Kind::cover, -1, -1};
    switch (c.verb) {
      // A tap on the cover toggles; open and close only tap when needed.
      case ControlCommand::Verb::open: if (fan.open() < 0.5f) fan.tap(cover, t); break;
      case ControlCommand::Verb::close: if (fan.open() >= 0.5f) fan.tap(cover, t); break;
      case ControlCommand::Verb::lock:
        if (!fan.set_lock(c.on, t)) return refuse("the lock is not available");
        break;
      case ControlCommand::Verb::grid: fan.set_grid(c.on, t); break;
      // Scene 0 (off) or the paper's magic (on), at run time: the reply says which.
      case ControlCommand::Verb::magic: fan.set_magic(c.on, t); return {{"ok", true}, {"magic", fan.magic()}};
      case ControlCommand::Verb::reorient:
        if (c.id < 0 || c.id >= fan.blade_count()) return refuse("no blade " + std::to_string(c.id));
        if (!fan.reorient(c.id, t)) return refuse("cannot re-orient to blade " + std::to_string(c.id));
        break;
      case ControlCommand::Verb::state: break;  // answered above
      case ControlCommand::Verb::screenshot: {
        std::string why;
        if (!display_.screenshot(tables_, i, c.path, &why)) return refuse(c.path + ": " + why);
        return {{"ok", true}, {"path", c.path}};
      }
      case ControlCommand::Verb::reload:
        if (std::string error = tables_.reload(); !error.empty()) {
          metrics_.reload(false);
          return refuse(error);
        }
        metrics_.reload(true);
        break;
      case ControlCommand::Verb::subscribe: break;  // the server streams gestures
      case ControlCommand::Verb::metrics: return {{"ok", true}, {"exposition", metrics_.exposition(monotonic_us())}};
    }
    return {{"ok", true}};
  }

 private:
  // Table `top`'s fields at the top (table 0's unless `table N state`, as
  // before there were several), and every table in `tables`.
  nlohmann::json state(std::size_t top) const {
    const PresentLatency& l = display_.latency();
    nlohmann::json all = nlohmann::json::array();
    for (std::size_t i = 0; i < tables_.size(); ++i) {
      all.push_back({{"table", i}, {"output", i < display_.size() ? display_.output(i) : ""},
                     {"mode", to_string(tables_.mode(i))}, {"at_rest", tables_.at_rest(i)},
                     {"width", tables_.width(i)}, {"height", tables_.height(i)},
                     {"frames_presented", i < display_.size() ? display_.frames_presented(i) : 0},
                     {"state", to_json(tables_.table(i).snapshot())}});
    }
    return {{"ok", true}, {"mode", to_string(tables_.mode(top))}, {"state", to_json(tables_.table(top).snapshot())},
            {"latency_ms", {{"p50", l.p50()}, {"p99", l.p99()}}}, {"frames_presented", display_.frames_presented()},
            {"tables", std::move(all)}};
  }

  static nlohmann::json refuse(const std::string& why) { return {{"ok", false}, {"error", why}}; }

  Tables& tables_;
  Display& display_;
  Metrics& metrics_;
};

}  // namespace

Control::Control() : signals_({SIGHUP, SIGTERM, SIGINT}), metrics_(monotonic_us()) {}

Control::~Control() = default;

bool Control::listen(const std::string& path, Tables& tables, Display& display, std::ostream& log) {
  try {
    server_ = std::make_unique<ControlServer>(path);
  } catch (const std::exception& e) {
    log << "fandeck: control socket: " << e.what() << '\n';
    return false;
  }
  commands_ = std::make_unique<Commands>(tables, display, metrics_);
  tables_ = &tables;
  display_ = &display;
  log_ = &log;
  return true;
}

void Control::watch(Schedule& schedule) {
  signal_slot_ = schedule.watch(signals_.fd());
  schedule.watch_all(server_->poll_fds());
  if (const int ms = server_->next_timeout_ms(schedule.now() / 1000); ms >= 0)
    schedule.wake_by(schedule.now() + ms * 1000LL);
  if (const std::int64_t w = notify_.watchdog_due_in_us(schedule.now()); w >= 0)
    schedule.wake_by(schedule.now() + w);
  if (!tables_->config().current().kiosk.metrics_file.empty()) schedule.wake_by(metrics_file_.next_us());
}

bool Control::dispatch(const Schedule& schedule) {
  now_us_ = schedule.now();
  bool running = true;
  if (schedule.ready(signal_slot_)) {
    if (signals_.take(SIGTERM) || signals_.take(SIGINT)) running = false;
    if (signals_.take(SIGHUP)) {
      notify_.reloading();
      metrics_.reload(tables_->reload().empty());
      display_->invalidate();
      notify_.ready();
    }
  }
  server_->handle_ready(schedule.fds(), now_us_ / 1000, *commands_);
  notify_.watchdog(now_us_);
  const std::string& file = tables_->config().current().kiosk.metrics_file;
  if (!file.empty() && metrics_file_.due(now_us_)) {
    std::string why;
    const bool written = metrics_.write_file(file, now_us_, &why);
    if (!written && !said_metrics_) *log_ << "fandeck: metrics file: " << why << '\n';
    said_metrics_ = !written;  // said once per spell of failures
  }
  return running;
}

void Control::publish(std::size_t table, const Gesture& g, int width, int height) {
  if (!server_ || !server_->subscriber_count()) return;
  nlohmann::ordered_json j = to_json(g, {width, height});
  if (tables_ && tables_->size() > 1) j["table"] = table;  // which fan, where there are several
  server_->publish(j.dump(), monotonic_us() / 1000);
}

}  // namespace fandeck
