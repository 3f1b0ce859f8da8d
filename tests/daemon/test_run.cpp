// `fandeck run` headless (SDL's offscreen driver), driven through its
// control socket: good, bad, oversized and stalled clients, SIGHUP with a
// bad file, and a clean exit on SIGTERM.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/kiosk/prometheus_reader.h"
#include "trace_util.h"

using namespace std::chrono_literals;

namespace {

int connect_to(const std::string& path) {
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  timeval tv{3, 0};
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

struct Daemon {
  pid_t pid = -1;
  std::string sock, log, config;
  explicit Daemon(const std::string& tag, const std::string& extra_config = "") {
    const std::string base = "/tmp/fandeck-run-" + tag + "-" + std::to_string(::getpid());
    sock = base + ".sock";
    log = base + ".log";
    config = base + ".toml";
    std::ofstream(config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n" << extra_config;
    pid = fork();
    if (pid == 0) {
      setenv("SDL_VIDEODRIVER", "offscreen", 1);
      freopen(log.c_str(), "w", stderr);
      execl(FANDECK_BIN, "fandeck", "run", "--window", "--config", config.c_str(), "--control", sock.c_str(), nullptr);
      _exit(127);
    }
    for (int i = 0; i < 100 && ::access(sock.c_str(), F_OK) != 0; ++i) std::this_thread::sleep_for(50ms);
  }
  std::string log_text() const {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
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

}  // namespace

TEST_CASE("fandeck run: commands on the control socket act on the fan") {
  Daemon d("cmd");
  REQUIRE(::access(d.sock.c_str(), F_OK) == 0);
  const std::string state = ask(d.sock, "state");
  CHECK_THAT(state, Catch::StartsWith(R"({"ok":true,"state":{"fan":{"blades":)") || Catch::Contains(R"("ok":true)"));
  CHECK_THAT(state, Catch::Contains(R"("label":"Reds")"));
  CHECK_THAT(state, Catch::Contains(R"("mode":"live")"));
  CHECK(ask(d.sock, "grid on") == R"({"ok":true})");
  std::this_thread::sleep_for(300ms);
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("grid":true)"));
  CHECK(ask(d.sock, "grid off") == R"({"ok":true})");
  std::this_thread::sleep_for(1500ms);  // the blades fly back and re-attach
  CHECK(ask(d.sock, "reorient 3") == R"({"ok":true})");
  CHECK_THAT(ask(d.sock, "reorient 99"), Catch::Contains(R"("ok":false)"));
  CHECK_THAT(ask(d.sock, "fly away"), Catch::Contains(R"("ok":false)"));
  std::this_thread::sleep_for(2500ms);  // upright and settled
  CHECK_THAT(ask(d.sock, "close"), Catch::Contains(R"("ok":true)"));
  std::this_thread::sleep_for(2000ms);
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("open":0)"));
}

TEST_CASE("fandeck run: oversized and stalled clients never stall the daemon") {
  Daemon d("abuse");
  REQUIRE(::access(d.sock.c_str(), F_OK) == 0);
  const std::string huge(64 * 1024, 'x');
  const std::string r = ask(d.sock, huge);
  CHECK((r.empty() || r.find(R"("ok":false)") != std::string::npos));
  std::vector<int> stalled;
  for (int i = 0; i < 5; ++i) stalled.push_back(connect_to(d.sock));  // connect and say nothing
  int half = connect_to(d.sock);
  (void)::write(half, "sta", 3);  // half a command, never finished
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("ok":true)"));
  CHECK(std::chrono::steady_clock::now() - t0 < 2s);
  for (int fd : stalled) ::close(fd);
  ::close(half);
}

TEST_CASE("fandeck run: SIGHUP with a bad file keeps the running configuration; SIGTERM ends it cleanly") {
  Daemon d("signals");
  REQUIRE(::access(d.sock.c_str(), F_OK) == 0);
  std::ofstream(d.config) << "[display]\nwidth = \"wide\"\n";
  kill(d.pid, SIGHUP);
  std::this_thread::sleep_for(500ms);
  CHECK_THAT(d.log_text(), Catch::Contains(d.config + ":2: ") && Catch::Contains("keeping the running configuration"));
  CHECK_THAT(ask(d.sock, "state"), Catch::Contains(R"("ok":true)"));
  const auto t0 = std::chrono::steady_clock::now();
  kill(d.pid, SIGTERM);
  int status = 0;
  waitpid(d.pid, &status, 0);
  d.pid = -1;
  CHECK(std::chrono::steady_clock::now() - t0 < 1s);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(::access(d.sock.c_str(), F_OK) != 0);  // the socket is gone
}

TEST_CASE("fandeck ctl metrics prints the Prometheus text format; [kiosk] metrics_file holds the same") {
  const std::string prom = "/tmp/fandeck-run-metrics-" + std::to_string(::getpid()) + ".prom";
  Daemon d("metrics", "[kiosk]\nmetrics_file = \"" + prom + "\"\n");
  REQUIRE(::access(d.sock.c_str(), F_OK) == 0);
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
