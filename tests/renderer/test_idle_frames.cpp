// `fandeck run` draws only when something changed: at rest, with nobody
// touching it and only questions on the control socket, it presents no
// frame; a command that moves the fan presents frames again. Frames are
// counted by the daemon (`ctl state` "frames_presented"), not timed. And
// the latency histogram those frames feed.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "daemon/present_latency.h"

using namespace std::chrono_literals;

namespace {

std::string ask(const std::string& path, const std::string& line) {
  int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return "";
  }
  timeval tv{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  const std::string out = line + "\n";
  (void)::write(fd, out.data(), out.size());
  std::string reply;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') reply += c;
  ::close(fd);
  return reply;
}

// The daemon answers once its loop runs; on a loaded machine its start (a
// GL context on llvmpipe) can outlast one read timeout, so ask again.
nlohmann::json state(const std::string& sock) {
  nlohmann::json j;
  for (int i = 0; i < 12 && !j.is_object(); ++i) {
    j = nlohmann::json::parse(ask(sock, "state"), nullptr, false);
    if (!j.is_object()) std::this_thread::sleep_for(100ms);
  }
  REQUIRE(j.is_object());
  return j;
}

// The daemon goes when the test ends, whichever way: a failed REQUIRE must
// not leave it running and holding ctest's output pipe.
struct Child {
  pid_t pid = -1;
  ~Child() {
    if (pid <= 0) return;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  }
};

}  // namespace

TEST_CASE("fandeck run presents no frame at rest, and frames again when a command moves the fan") {
  const std::string base = "/tmp/fandeck-idle-" + std::to_string(::getpid());
  const std::string sock = base + ".sock", config = base + ".toml", log = base + ".log";
  std::ofstream(config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n";
  Child child;
  const pid_t pid = child.pid = fork();
  if (pid == 0) {
    setenv("SDL_VIDEODRIVER", "offscreen", 1);
    freopen(log.c_str(), "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(FANDECK_BIN, "fandeck", "run", "--window", "--config", config.c_str(), "--control", sock.c_str(), nullptr);
    _exit(127);
  }
  for (int i = 0; i < 200 && ::access(sock.c_str(), F_OK) != 0; ++i) std::this_thread::sleep_for(50ms);
  REQUIRE(::access(sock.c_str(), F_OK) == 0);

  // Settled: two answers half a second apart with the same count.
  std::uint64_t before = 0;
  bool settled = false;
  for (int i = 0; i < 40 && !settled; ++i) {
    before = state(sock)["frames_presented"].get<std::uint64_t>();
    std::this_thread::sleep_for(500ms);
    settled = state(sock)["frames_presented"].get<std::uint64_t>() == before;
  }
  REQUIRE(settled);
  CHECK(before >= 1);  // the first frame, at least
  // An idle spell full of questions: nothing is drawn for them.
  for (int i = 0; i < 20; ++i) {
    const auto s = state(sock);
    CHECK(s["frames_presented"].get<std::uint64_t>() == before);
    CHECK(s["latency_ms"].contains("p50"));
    CHECK(s["latency_ms"].contains("p99"));
    std::this_thread::sleep_for(75ms);
  }
  CHECK(ask(sock, "grid on") == R"({"ok":true})");
  std::uint64_t after = before;
  for (int i = 0; i < 100 && after <= before + 1; ++i) after = state(sock)["frames_presented"].get<std::uint64_t>();
  CHECK(after > before + 1);  // the blades fly into the grid, frame by frame

  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  child.pid = -1;
  CHECK(WIFEXITED(st));
  std::remove(config.c_str()), std::remove(log.c_str());
}

TEST_CASE("Present latency keeps p50 and p99 of its samples to a quarter millisecond") {
  fandeck::PresentLatency l;
  CHECK(l.p50() < 0);  // nothing presented yet: unknown
  for (int i = 0; i < 98; ++i) l.record(4.1);
  l.record(30.0), l.record(250.0);  // one slow frame, one beyond the histogram
  CHECK(l.count() == 100);
  CHECK(l.p50() == Approx(4.125));
  CHECK(l.p99() == Approx(30.125));
  CHECK(l.quantile(1.0) == Approx(199.875));  // the last bucket holds everything later
  l.record(-3);  // a clock step back counts as no latency
  CHECK(l.buckets()[0] == 1);
}
