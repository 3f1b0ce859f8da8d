// Faults the kiosk must survive: the display going away, a crowd on the
// control socket, a clock that jumps, a flooding touchscreen, a recording
// too big for the memory it may use.
#include <SDL.h>
#include <linux/input.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "daemon/mt_decoder.h"
#include "daemon/run.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "hostile_files.h"
#include "run_daemon.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::TempFile;
using nlohmann::json;

namespace {

Contact finger(std::int32_t id, ContactState state, double nx, double ny) {
  Contact c;
  c.id = id;
  c.state = state;
  c.nx = nx;
  c.ny = ny;
  c.x_mm = nx * 520;
  c.y_mm = ny * 290;
  return c;
}

}  // namespace

TEST_CASE("the display lost while running: a clear log line and exit 1") {
  const std::string base = "/tmp/fandeck-lost-" + std::to_string(::getpid());
  TempFile config(".toml", "[display]\nwidth = 320\nheight = 200\nfullscreen = false\n");
  test::NotifySocket notify(base + ".notify");
  setenv("SDL_VIDEODRIVER", "offscreen", 1);
  setenv("NOTIFY_SOCKET", notify.path.c_str(), 1);
  // What SDL tells us when the GPU or the display goes away, sent once the
  // daemon is up (sd_notify READY=1).
  std::thread gpu([&] {
    if (notify.wait_for("READY=1")) {
      SDL_Event ev{};
      ev.type = SDL_RENDER_DEVICE_RESET;
      SDL_PushEvent(&ev);
    }
  });
  RunOptions o;
  o.config_path = config.path;
  o.control_path = base + ".sock";
  o.window = true;
  std::ostringstream log;
  const int status = run(o, log);
  gpu.join();
  unsetenv("NOTIFY_SOCKET");
  CHECK(status == 1);
  CHECK_THAT(log.str(), Catch::Contains("fandeck: display lost (the render device was reset); exiting so that systemd starts us again\n"));
  CHECK_THAT(log.str(), !Catch::Contains("fandeck: stopping"));
}

namespace {
// A `state` answer: the state's top level has gained fields before "ok"
// (frames_presented, latency_ms, mode), so it is read as JSON, not by its
// first bytes (matching those, no answer counted, and the wait for the
// descriptors to come back asked 20 000 times: the minutes it once took).
bool is_state(const std::string& reply) {
  const json j = json::parse(reply, nullptr, false);
  return j.is_object() && j.value("ok", false) && j.contains("state");
}
}  // namespace

// Sockets are counted, not all descriptors: the fan moving to the grid
// gives its labels new pixel sizes, and SDL_ttf opens the font file once
// per size the text cache keeps (bounded by Style's label sizes). Counting
// every descriptor, that looked like a leak and the wait never settled.
TEST_CASE("1 000 control clients at once: bounded, no descriptor leaks, the daemon goes on") {
  // The CPU renderer: a GL driver may open descriptors of its own after the
  // first frame, which would blur the count this test is about.
  test::Daemon d("crowd", "renderer = \"cpu\"\n");
  REQUIRE(d.ready);
  const int sockets_before = test::socket_count(d.pid);
  CHECK(test::ask(d.sock, "grid on") == R"({"ok":true})");  // the fan moves through the crowd
  std::vector<int> crowd;
  for (int i = 0; i < 1000; ++i) {
    const int fd = test::connect_to(d.sock);
    REQUIRE(fd >= 0);  // queued by the kernel, not refused
    (void)::write(fd, "state\n", 6);
    crowd.push_back(fd);
  }
  int answered = 0, refused = 0;
  for (int fd : crowd) {
    const std::string reply = test::read_line(fd);
    if (is_state(reply)) ++answered;
    if (reply == R"({"error":"too many clients","ok":false})") ++refused;
    ::close(fd);
  }
  CHECK(answered + refused == 1000);  // everyone heard back
  CHECK(answered >= 32);              // at least a full house was served
  CHECK(test::socket_count(d.pid) <= sockets_before + 32);
  // Every closed client is let go: the descriptors come back. Counted while
  // the asking connection is open (the daemon reaps it on its next round).
  bool back = false;
  for (int i = 0; i < 20000 && !back; ++i) {
    const int probe = test::connect_to(d.sock);
    (void)::write(probe, "state\n", 6);
    back = is_state(test::read_line(probe)) && test::socket_count(d.pid) <= sockets_before + 1;
    ::close(probe);
  }
  CHECK(back);
  CHECK(d.wait_state([](const json& fan) { return fan["grid"] == true; }));
}

TEST_CASE("event times that jump back or hours forward: the fan stays whole and gestures go on") {
  Table table(table_options(default_config(), 1920, 1080));
  std::vector<GestureType> seen;
  table.on_gesture = [&](const Gesture& g) { seen.push_back(g.type); };
  std::int64_t t = 1'000'000;
  table.feed(TouchFrame{t, {finger(1, ContactState::down, 0.5, 0.5)}});
  table.feed(TouchFrame{t + 10'000, {finger(1, ContactState::move, 0.52, 0.5)}});
  table.feed(TouchFrame{t - 500'000, {finger(1, ContactState::move, 0.54, 0.5)}});  // backwards
  const std::int64_t later = t + 3LL * 3600 * 1'000'000;                            // three hours on
  table.feed(TouchFrame{later, {finger(1, ContactState::move, 0.56, 0.5)}});
  table.feed(TouchFrame{later + 10'000, {finger(1, ContactState::up, 0.56, 0.5)}});
  table.advance_to(later + 5'000'000);
  CHECK(finite(table.snapshot()));
  CHECK(table.now_us() == later + 5'000'000);
  // A drag after all that is still a drag.
  seen.clear();
  // On the blade that was dragged, where it stays (leafed blades stay put).
  const FanSnapshot snap = table.snapshot();  // kept: b refers into it
  const BladeSnapshot& b = snap.blades[6];
  const glm::vec2 on = b.pivot + 0.8f * (b.tip - b.pivot);
  REQUIRE(table.fan().hit_test(on).kind == Part::Kind::blade);
  const double x = on.x / 1920, y = on.y / 1080;
  std::int64_t t2 = later + 6'000'000;
  table.feed(TouchFrame{t2, {finger(2, ContactState::down, x, y)}});
  for (int k = 1; k <= 10; ++k) table.feed(TouchFrame{t2 += 8000, {finger(2, ContactState::move, x + k * 0.006, y)}});
  table.feed(TouchFrame{t2 += 8000, {finger(2, ContactState::up, x + 0.06, y)}});
  table.advance_to(t2 + 1'000'000);
  CHECK(std::count(seen.begin(), seen.end(), GestureType::drag_begin) == 1);
  CHECK(std::count(seen.begin(), seen.end(), GestureType::drag_end) == 1);
  CHECK(finite(table.snapshot()));
}

TEST_CASE("a touchscreen flooding 20 000 events a second for a minute: every frame decoded, the fan whole") {
  DeviceInfo d;
  d.abs[ABS_MT_SLOT] = AbsAxis{0, 0, 9, 0, 0, 0};
  d.abs[ABS_MT_TRACKING_ID] = AbsAxis{0, 0, 65535, 0, 0, 0};
  d.abs[ABS_MT_POSITION_X] = AbsAxis{0, 0, 4095, 0, 0, 10};
  d.abs[ABS_MT_POSITION_Y] = AbsAxis{0, 0, 4095, 0, 0, 10};
  for (auto& [code, a] : d.abs) d.codes[EV_ABS].insert(code);
  MtDecoder dec(d);
  Table table(table_options(default_config(), 1920, 1080));
  std::size_t frames = 0;
  // Ten fingers, five events each per report, 400 reports a second.
  const int reports = 60 * 400;
  for (int r = 0; r < reports; ++r) {
    const std::int64_t t = r * 2500LL;
    for (int s = 0; s < 10; ++s) {
      dec.feed({t, EV_ABS, ABS_MT_SLOT, s});
      if (r == 0) dec.feed({t, EV_ABS, ABS_MT_TRACKING_ID, s + 1});
      dec.feed({t, EV_ABS, ABS_MT_POSITION_X, 400 + s * 300 + (r % 200)});
      dec.feed({t, EV_ABS, ABS_MT_POSITION_Y, 2000 + ((r * 7 + s) % 300)});
    }
    if (auto f = dec.feed({t, EV_SYN, SYN_REPORT, 0})) {
      ++frames;
      table.feed(*f);
    }
  }
  CHECK(frames == static_cast<std::size_t>(reports));
  CHECK(finite(table.snapshot()));
}

TEST_CASE("out of memory while reading a recording is reported as path: reason") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("skipped: AddressSanitizer reserves more address space than any limit this test sets");
#else
  // A legal 40 MiB recording, read by a process allowed 16 MiB more than it
  // already uses. CTest runs each case in a fresh process; run alone, the
  // binary's earlier cases can leave room in its heap that this limit misses.
  std::string text = "A: 2f 0 9 0 0\nA: 35 0 1000 0 0\nA: 36 0 1000 0 0\nA: 39 0 65535 0 0\n";
  text.reserve(41u << 20);
  for (long i = 0; text.size() < (40u << 20); ++i)
    text += "E: " + std::to_string(i / 1000) + "." + std::to_string(100000 + i % 1000) + " 3 35 " + std::to_string(i % 900) + "\nE: " +
            std::to_string(i / 1000) + "." + std::to_string(100000 + i % 1000) + " 0 0 0\n";
  TempFile f(".evemu", std::move(text));
  int pipefd[2];
  REQUIRE(pipe(pipefd) == 0);
  const pid_t pid = fork();
  if (pid == 0) {
    // Large blocks from fresh mappings, never from what the test process
    // freed before: only then does the limit below bound the reader.
    mallopt(M_MMAP_THRESHOLD, 64 << 10);
    malloc_trim(0);
    std::ifstream status("/proc/self/status");
    long vm_kb = 0;
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmSize:", 0) == 0) vm_kb = std::stol(line.substr(7));
    rlimit lim{static_cast<rlim_t>(vm_kb + 16 * 1024) * 1024, static_cast<rlim_t>(vm_kb + 16 * 1024) * 1024};
    setrlimit(RLIMIT_AS, &lim);
    std::string what = "read it all";
    try {
      read_recording(f.path);
    } catch (const InputError& e) {
      what = e.what();
    } catch (...) {
      what = "another exception";
    }
    (void)::write(pipefd[1], what.data(), what.size());
    _exit(0);
  }
  ::close(pipefd[1]);
  std::string what;
  char buf[512];
  for (ssize_t n; (n = ::read(pipefd[0], buf, sizeof buf)) > 0;) what.append(buf, static_cast<std::size_t>(n));
  ::close(pipefd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(what == f.path + ": out of memory reading the recording (more than this process may use)");
#endif
}
