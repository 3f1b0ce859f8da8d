// Control: the run loop's part that answers the operator: the control
// socket's commands, SIGHUP (reload) and SIGTERM/SIGINT (stop), and
// systemd's notify protocol (ready, reloading, watchdog).
//
// Create it before the display: SDL installs its own SIGINT/SIGTERM
// handlers only where none is set. The socket opens once the display is up
// (listen()), since its commands act on the tables and the screen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "daemon/control.h"
#include "daemon/control_signals.h"
#include "daemon/metrics.h"
#include "daemon/notify.h"
#include "daemon/run_schedule.h"

namespace fandeck {

struct Gesture;
class Display;
class Schedule;
class Tables;

class Control {
 public:
  Control();
  ~Control();

  // Opens the control socket for commands on `tables` and `display`; false
  // (logged) when it cannot be bound.
  bool listen(const std::string& path, Tables& tables, Display& display, std::ostream& log);
  const std::string& path() const { return server_->path(); }
  ServiceNotifier& notify() { return notify_; }
  Metrics& metrics() { return metrics_; }

  // The signal pipe, the socket and its clients' timeouts, the watchdog.
  void watch(Schedule& schedule);
  // Signals, commands, the watchdog ping, the metrics file. False once
  // asked to stop.
  bool dispatch(const Schedule& schedule);
  // Streams table `table`'s gesture to the `subscribe` clients.
  void publish(std::size_t table, const Gesture& gesture, int width, int height);

 private:
  SignalPipe signals_;
  ServiceNotifier notify_;
  Metrics metrics_;
  Every metrics_file_{15'000'000};  // [kiosk] metrics_file is rewritten this often
  std::unique_ptr<ControlServer> server_;
  std::unique_ptr<ControlHandler> commands_;
  Tables* tables_ = nullptr;
  Display* display_ = nullptr;
  std::ostream* log_ = nullptr;
  bool said_metrics_ = false;
  int signal_slot_ = -1;
  std::int64_t now_us_ = 0;
};

}  // namespace fandeck
