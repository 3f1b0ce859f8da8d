#include "daemon/run.h"

#include <ostream>

#include "daemon/commands.h"
#include "daemon/config.h"
#include "daemon/run_control.h"
#include "daemon/run_display.h"
#include "daemon/run_schedule.h"
#include "daemon/run_sources.h"
#include "daemon/run_tables.h"

namespace fandeck {

namespace {

Config initial_config(const RunOptions& o, std::ostream& log, std::string& path, bool& ok) {
  ok = true;
  path = config_path_or_default(o.config_path);
  if (path.empty()) {
    log << "fandeck: no configuration file; using the built-in defaults\n";
    return default_config();
  }
  ConfigLoad load = load_config(path);
  if (!load) {
    log << load.error << '\n';
    ok = false;
    return default_config();
  }
  return *load.config;
}

// One round per wake-up: every part says what it waits for, one poll(),
// then each part handles what is ready. False once asked to stop.
bool round(Schedule& schedule, Sources& sources, Tables& tables, Display& display, Control& control) {
  sources.watch(schedule);
  tables.watch(schedule);
  display.watch(schedule, tables);
  control.watch(schedule);
  schedule.wait();
  // Touches first, at their own stamps: a frame the device sent before a
  // timeout that woke us must reach the recogniser before that timeout
  // fires (a second tap already queued is a double tap, as in a replay).
  // Then the tables come to the time poll() returned, before anything else
  // acts on them, and no further this round (the drawing included): a
  // kernel stamps a frame as it hands it over, so every frame stamped
  // before that time has just been read, and each is applied at its stamp.
  const std::vector<std::int64_t> touched = sources.dispatch(schedule, tables);
  for (std::size_t i = 0; i < touched.size(); ++i)
    if (touched[i] >= 0) display.touched(i, touched[i]);
  tables.advance_to(schedule.now());
  bool running = control.dispatch(schedule);
  running = display.pump(tables) && running;
  display.frame(tables);
  return running && display.lost().empty();
}

}  // namespace

int run(const RunOptions& o, std::ostream& log) {
  Control control;  // signals first: SDL only installs its own where none is set
  std::string config_path;
  bool config_ok = true;
  Config initial = initial_config(o, log, config_path, config_ok);
  if (!config_ok) return exit_bad_input;
  LiveConfig config(config_path, initial);

  DisplaySettings shown = config.current().display;
  if (!o.renderer.empty()) shown.renderer = o.renderer;  // --renderer
  auto display = Display::open(shown, config.current(), o.window, log);
  if (!display) return exit_failure;
  std::vector<Tables::Size> outputs;
  for (std::size_t i = 0; i < display->size(); ++i) outputs.push_back({display->width(i), display->height(i)});
  Tables tables(config, outputs, o.rotation, log);
  const std::string socket = o.control_path.empty() ? config.current().control.socket : o.control_path;
  if (!control.listen(socket, tables, *display, log)) return exit_failure;
  tables.on_gesture([&](std::size_t i, const Gesture& g) {
    control.metrics().gesture(g.type);
    control.publish(i, g, tables.width(i), tables.height(i));
  });
  Sources sources(config.current(), o.touch_recordings, log);
  tables.report_to(control.metrics());
  display->report_to(control.metrics());
  sources.report_to(control.metrics());

  tables.advance_to(monotonic_us());
  display->frame(tables);
  control.notify().ready();  // the display is up and the first frame is on it
  control.notify().status("running");
  log << "fandeck: running on " << display->width() << "x" << display->height();
  for (std::size_t i = 1; i < display->size(); ++i) log << " and " << display->width(i) << "x" << display->height(i);
  log << ", control socket " << control.path() << '\n';

  Schedule schedule;
  const std::int64_t stop_us = o.exit_after_ms >= 0 ? monotonic_us() + o.exit_after_ms * 1000LL : -1;
  for (bool running = true; running;) {
    schedule.begin(monotonic_us());
    if (stop_us >= 0 && schedule.now() >= stop_us) break;
    if (stop_us >= 0) schedule.wake_by(stop_us);
    running = round(schedule, sources, tables, *display, control);
  }
  control.notify().stopping();
  if (!display->lost().empty()) {
    log << "fandeck: display lost (" << display->lost() << "); exiting so that systemd starts us again\n";
    return exit_failure;
  }
  log << "fandeck: stopping\n";
  return exit_ok;
}

}  // namespace fandeck
