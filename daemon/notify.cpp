#include "daemon/notify.h"

#include <cstdlib>
#include <string>

#include <systemd/sd-daemon.h>

namespace fandeck {

ServiceNotifier::ServiceNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  under_systemd_ = socket && *socket;
  std::uint64_t usec = 0;
  // > 0 only if WATCHDOG_USEC is set and WATCHDOG_PID (if set) is us.
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_period_us_ = static_cast<std::int64_t>(usec / 2);
  }
}

bool ServiceNotifier::send(std::string_view message) {
  if (!under_systemd_) return false;
  const std::string m(message);  // sd_notify wants a C string
  return sd_notify(0, m.c_str()) > 0;
}

void ServiceNotifier::ready() { send("READY=1"); }
void ServiceNotifier::stopping() { send("STOPPING=1"); }
void ServiceNotifier::reloading() { send("RELOADING=1"); }

void ServiceNotifier::status(std::string_view text) {
  std::string m = "STATUS=";
  for (char c : text) m += (c == '\n') ? ' ' : c;  // one assignment per line
  send(m);
}

bool ServiceNotifier::watchdog(std::int64_t now_us) {
  if (watchdog_period_us_ <= 0) return false;
  if (pinged_ && now_us - last_ping_us_ < watchdog_period_us_) return false;
  pinged_ = true;
  last_ping_us_ = now_us;
  send("WATCHDOG=1");
  return true;
}

std::int64_t ServiceNotifier::watchdog_due_in_us(std::int64_t now_us) const {
  if (watchdog_period_us_ <= 0) return -1;
  if (!pinged_) return 0;
  const std::int64_t due = last_ping_us_ + watchdog_period_us_ - now_us;
  return due > 0 ? due : 0;
}

}  // namespace fandeck
