// ServiceNotifier: the daemon's side of systemd's Type=notify protocol
// (sd_notify from libsystemd). Every call is a no-op when the process was not
// started by systemd (no NOTIFY_SOCKET), so `fandeck run` behaves the same
// from a shell.
//
// The watchdog interval comes from WATCHDOG_USEC (sd_watchdog_enabled);
// WATCHDOG=1 is sent at half of it, from the main loop, so a hung loop is
// what systemd notices. Time is passed in (monotonic microseconds) so the
// loop decides when to ping and tests need no clock.
#pragma once

#include <cstdint>
#include <string_view>

namespace fandeck {

class ServiceNotifier {
 public:
  ServiceNotifier();  // reads NOTIFY_SOCKET / WATCHDOG_USEC once

  bool under_systemd() const { return under_systemd_; }
  // 0 when systemd set no watchdog for this process.
  std::int64_t watchdog_period_us() const { return watchdog_period_us_; }

  void ready();                         // READY=1: display up, first frame presented
  void stopping();                      // STOPPING=1: on the way out
  void status(std::string_view text);   // STATUS=<text>, shown by systemctl status
  void reloading();                     // RELOADING=1 (send ready() when done)

  // Sends WATCHDOG=1 if half the interval has passed since the last ping
  // (the first call always pings). Returns whether it pinged.
  bool watchdog(std::int64_t now_us);
  // Microseconds until the next ping is due (for a poll timeout); -1 if none.
  std::int64_t watchdog_due_in_us(std::int64_t now_us) const;

 private:
  bool send(std::string_view message);

  bool under_systemd_ = false;
  std::int64_t watchdog_period_us_ = 0;
  std::int64_t last_ping_us_ = 0;
  bool pinged_ = false;
};

}  // namespace fandeck
