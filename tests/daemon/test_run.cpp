// `fandeck run` headless (SDL's offscreen driver), driven through its
// control socket: good, bad, oversized and stalled clients, SIGHUP with a
// bad file, and a clean exit on SIGTERM.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <poll.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/kiosk/prometheus_reader.h"
#include "trace_util.h"

namespace {

using nlohmann::json;

// The longest any one wait may take before the test gives up: a guard
// against a hung daemon, never what the test waits for.
constexpr int guard_ms = 30000;

int connect_to(const std::string& path) {
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  timeval tv{guard_ms / 1000, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

// One command, one reply line ("" if the daemon dropped us).
std::string ask(const std::string& path, const std::string& line) {
  int fd = connect_to(path);
  if (fd < 0) return "no connection";
  std::string out = line + "\n";
  (void)::write(fd, out.data(), out.size());
  std::string reply;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') reply += c;
  ::close(fd);
  return reply;
}

// Whether the peer has hung up on `fd` (without waiting).
bool hung_up(int fd) {
  char c;
  const ssize_t n = ::recv(fd, &c, 1, MSG_DONTWAIT | MSG_PEEK);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
}

// Plays systemd's side of sd_notify: the daemon says READY=1 once its
// first frame is up, RELOADING=1 / READY=1 around a reload, STOPPING=1.
struct NotifySocket {
  std::string path;
  int fd = -1;
  explicit NotifySocket(std::string p) : path(std::move(p)) {
    fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
    ::unlink(path.c_str());
    REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  }
  ~NotifySocket() {
    ::close(fd);
    ::unlink(path.c_str());
  }
  // Reads datagrams until one holds `what`; false if none does before the guard.
  bool wait_for(const std::string& what) {
    for (;;) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, guard_ms) != 1) return false;
      char buf[512];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n > 0 && std::string(buf, static_cast<std::size_t>(n)).find(what) != std::string::npos) return true;
    }
  }
};

struct Daemon {
  pid_t pid = -1;
  std::string sock, log, config;
  std::unique_ptr<NotifySocket> notify;
  bool ready = false;
  explicit Daemon(const std::string& tag, const std::string& extra_config = "") {
    const std::string base = "/tmp/fandeck-run-" + tag + "-" + std::to_string(::getpid());
    sock = base + ".sock";
    log = base + ".log";
    config = base + ".toml";
    notify = std::make_unique<NotifySocket>(base + ".notify");
    std::ofstream(config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n" << extra_config;
    pid = fork();
    if (pid == 0) {
      setenv("SDL_VIDEODRIVER", "offscreen", 1);
      setenv("NOTIFY_SOCKET", notify->path.c_str(), 1);
      freopen(log.c_str(), "w", stderr);
      execl(FANDECK_BIN, "fandeck", "run", "--window", "--config", config.c_str(), "--control", sock.c_str(), nullptr);
      _exit(127);
    }
    ready = notify->wait_for("READY=1");  // the socket is bound before the first frame
  }
  std::string log_text() const {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The fan's state, asked for until `holds` is true of it; false if it
  // never is within `asks` answers (each answer is one turn of the loop).
  template <typename Pred>
  bool wait_state(Pred holds, int asks = 20000) {
    for (int i = 0; i < asks; ++i) {
      const json reply = json::parse(ask(sock, "state"), nullptr, false);
      if (reply.is_object() && reply.value("ok", false) && holds(reply["state"]["fan"])) return true;
    }
    return false;
  }
  ~Daemon() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    std::remove(log.c_str());
    std::remove(config.c_str());
  }
};

bool all_attached(const json& blades) {
  for (const json& b : blades) {
    if (!b.value("attached", true)) return false;
    if (b.contains("children") && !all_attached(b["children"])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("fandeck run: commands on the control socket act on the fan") {
  Daemon d("cmd");
  REQUIRE(d.ready);
  const json state = json::parse(ask(d.sock, "state"));
  CHECK(state["ok"] == true);
  REQUIRE(state["state"]["fan"]["blades"].is_array());
  CHECK(state["state"]["fan"]["blades"][0]["label"] == "Reds");
  CHECK(state["mode"] == "live");
  CHECK(ask(d.sock, "grid on") == R"({"ok":true})");
  CHECK(d.wait_state([](const json& fan) { return fan["grid"] == true; }));
  CHECK(ask(d.sock, "grid off") == R"({"ok":true})");
  // The blades fly back and re-attach.
  CHECK(d.wait_state([](const json& fan) { return fan["grid"] == false && all_attached(fan["blades"]); }));
  CHECK(ask(d.sock, "reorient 3") == R"({"ok":true})");
  CHECK_THAT(ask(d.sock, "reorient 99"), Catch::Contains(R"("ok":false)"));
  CHECK_THAT(ask(d.sock, "fly away"), Catch::Contains(R"("ok":false)"));
  CHECK(ask(d.sock, "close") == R"({"ok":true})");
  CHECK(d.wait_state([](const json& fan) { return fan["open"] == 0.0; }));
}

TEST_CASE("fandeck run: oversized and stalled clients never stall the daemon") {
  Daemon d("abuse");
  REQUIRE(d.ready);
  // An oversized command is answered with the reason, then the connection ends.
  const int big = connect_to(d.sock);
  const std::string huge(64 * 1024, 'x');
  (void)::write(big, huge.data(), huge.size());
  std::string reply;
  char c;
  while (::read(big, &c, 1) == 1 && c != '\n') reply += c;
  CHECK(reply == R"({"error":"command longer than 4096 bytes","ok":false})");
  CHECK(::read(big, &c, 1) <= 0);
  ::close(big);
  std::vector<int> stalled;
  for (int i = 0; i < 5; ++i) stalled.push_back(connect_to(d.sock));  // connect and say nothing
  int half = connect_to(d.sock);
  (void)::write(half, "sta", 3);  // half a command, never finished
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("ok":true)"));
  // Answered while the stalled clients are still connected: the daemon did
  // not wait for them to time out (they are dropped only after 10 s idle).
  for (int fd : stalled) CHECK_FALSE(hung_up(fd));
  CHECK_FALSE(hung_up(half));
  for (int fd : stalled) ::close(fd);
  ::close(half);
}

TEST_CASE("fandeck run: SIGHUP with a bad file keeps the running configuration; SIGTERM ends it cleanly") {
  Daemon d("signals");
  REQUIRE(d.ready);
  std::ofstream(d.config) << "[display]\nwidth = \"wide\"\n";
  kill(d.pid, SIGHUP);
  CHECK(d.notify->wait_for("RELOADING=1"));
  CHECK(d.notify->wait_for("READY=1"));  // the reload is over
  CHECK_THAT(d.log_text(), Catch::Contains(d.config + ":2: ") && Catch::Contains("keeping the running configuration"));
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("ok":true)"));
  kill(d.pid, SIGTERM);
  CHECK(d.notify->wait_for("STOPPING=1"));
  int status = 0;
  waitpid(d.pid, &status, 0);
  d.pid = -1;
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(::access(d.sock.c_str(), F_OK) != 0);  // the socket is gone
}

TEST_CASE("fandeck ctl metrics prints the Prometheus text format; [kiosk] metrics_file holds the same") {
  const std::string prom = "/tmp/fandeck-run-metrics-" + std::to_string(::getpid()) + ".prom";
  Daemon d("metrics", "[kiosk]\nmetrics_file = \"" + prom + "\"\n");
  REQUIRE(d.ready);
  auto r = fandeck::test::run(std::string(FANDECK_BIN) + " ctl --control " + d.sock + " metrics");
  REQUIRE(r.status == 0);
  const auto e = fandeck::test::read_exposition(r.out);
  CHECK(e.value("fandeck_frames_presented_total") >= 1);  // the first frame
  CHECK(e.value("fandeck_frame_seconds_count") == e.value("fandeck_frames_presented_total"));
  CHECK(e.value("fandeck_config_reloads_total{result=\"applied\"}") == 0);
  CHECK(e.types.at("fandeck_input_to_present_seconds") == "histogram");
  CHECK(e.value("fandeck_uptime_seconds") >= 0);
  ask(d.sock, "state");  // the round that answered metrics has written the file by now
  std::ifstream in(prom);
  std::stringstream file;
  file << in.rdbuf();
  CHECK(fandeck::test::read_exposition(file.str()).value("fandeck_frames_presented_total") >= 1);
  std::remove(prom.c_str());
}
