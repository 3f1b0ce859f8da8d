#include <catch2/catch.hpp>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "daemon/control_signals.h"
#include "daemon/notify.h"

using namespace fandeck;
namespace fs = std::filesystem;

namespace {

// Plays systemd's side: a datagram socket named by NOTIFY_SOCKET.
struct FakeSystemd {
  fs::path dir;
  int fd = -1;
  FakeSystemd(const char* watchdog_usec) {
    std::string t = (fs::temp_directory_path() / "fandeck-notify-XXXXXX").string();
    dir = mkdtemp(t.data());
    const std::string path = (dir / "notify").string();
    fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
    REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    setenv("NOTIFY_SOCKET", path.c_str(), 1);
    unsetenv("WATCHDOG_PID");
    if (watchdog_usec) {
      setenv("WATCHDOG_USEC", watchdog_usec, 1);
    } else {
      unsetenv("WATCHDOG_USEC");
    }
  }
  ~FakeSystemd() {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    close(fd);
    fs::remove_all(dir);
  }
  std::string next() {  // "" if nothing arrives
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1000) != 1) return "";
    char buf[512];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  }
  bool quiet() {
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, 0) == 0;
  }
};

}  // namespace

TEST_CASE("notify: READY, STATUS, STOPPING and the watchdog at half its interval") {
  FakeSystemd systemd("2000000");
  ServiceNotifier n;
  CHECK(n.under_systemd());
  CHECK(n.watchdog_period_us() == 1000000);

  n.status("loading\nconfig");
  CHECK(systemd.next() == "STATUS=loading config");
  n.ready();
  CHECK(systemd.next() == "READY=1");

  CHECK(n.watchdog_due_in_us(5'000'000) == 0);
  CHECK(n.watchdog(5'000'000));  // the first call pings at once
  CHECK(systemd.next() == "WATCHDOG=1");
  CHECK_FALSE(n.watchdog(5'999'999));
  CHECK(n.watchdog_due_in_us(5'400'000) == 600'000);
  CHECK(systemd.quiet());
  CHECK(n.watchdog(6'000'000));
  CHECK(systemd.next() == "WATCHDOG=1");

  n.reloading();
  CHECK(systemd.next() == "RELOADING=1");
  n.stopping();
  CHECK(systemd.next() == "STOPPING=1");
}

TEST_CASE("notify: no watchdog unless systemd asked for one") {
  FakeSystemd systemd(nullptr);
  ServiceNotifier n;
  CHECK(n.under_systemd());
  CHECK(n.watchdog_period_us() == 0);
  CHECK(n.watchdog_due_in_us(0) == -1);
  CHECK_FALSE(n.watchdog(10'000'000));
  CHECK(systemd.quiet());
}

TEST_CASE("notify: outside systemd every call is a no-op") {
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  ServiceNotifier n;
  CHECK_FALSE(n.under_systemd());
  n.ready();
  n.status("x");
  n.stopping();
  CHECK_FALSE(n.watchdog(1));
}

TEST_CASE("signals: SIGHUP and SIGTERM become readable flags") {
  SignalPipe signals{SIGHUP, SIGTERM};
  pollfd p{signals.fd(), POLLIN, 0};
  CHECK(poll(&p, 1, 0) == 0);
  CHECK_FALSE(signals.take(SIGHUP));

  REQUIRE(raise(SIGHUP) == 0);
  REQUIRE(raise(SIGHUP) == 0);  // two arrivals before the loop looks: one reload
  p.revents = 0;
  CHECK(poll(&p, 1, 1000) == 1);
  CHECK(signals.take(SIGHUP));
  CHECK_FALSE(signals.take(SIGHUP));
  CHECK_FALSE(signals.take(SIGTERM));
  p.revents = 0;
  CHECK(poll(&p, 1, 0) == 0);  // drained

  REQUIRE(raise(SIGTERM) == 0);
  CHECK(signals.take(SIGTERM));
  CHECK_FALSE(signals.take(SIGHUP));

  CHECK_THROWS(SignalPipe{SIGUSR1});  // only one at a time
}

namespace {
volatile sig_atomic_t previous_handler_calls = 0;
void previous_handler(int) { previous_handler_calls = previous_handler_calls + 1; }
}  // namespace

TEST_CASE("signals: the previous handlers come back") {
  struct sigaction mine {};
  mine.sa_handler = previous_handler;
  sigemptyset(&mine.sa_mask);
  struct sigaction original {};
  REQUIRE(sigaction(SIGHUP, &mine, &original) == 0);
  previous_handler_calls = 0;
  {
    SignalPipe signals{SIGHUP};
    struct sigaction during {};
    sigaction(SIGHUP, nullptr, &during);
    CHECK(during.sa_handler != previous_handler);  // the pipe's own handler is in place...
    CHECK(during.sa_handler != SIG_DFL);
    CHECK(during.sa_handler != SIG_IGN);
    REQUIRE(raise(SIGHUP) == 0);
    CHECK(signals.take(SIGHUP));  // ...and it, not the previous one, saw the signal
    CHECK(previous_handler_calls == 0);
  }
  struct sigaction after {};
  sigaction(SIGHUP, nullptr, &after);
  CHECK(after.sa_handler == previous_handler);
  REQUIRE(raise(SIGHUP) == 0);
  CHECK(previous_handler_calls == 1);  // the previous handler runs again
  sigaction(SIGHUP, &original, nullptr);
}
