// `fandeck run` on a mocked touchscreen, with each backend (libevdev on the
// node, libinput on the seat): the gestures it publishes on the control
// socket and the state its fan settles in are what `fandeck replay` gives
// for the same recording. Every wait is on the notify or control socket.
#include <poll.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "daemon/config.h"
#include "daemon/gesture_json.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "run_daemon.h"
#include "tests/umock/live_frames.h"

using namespace fandeck;
using namespace fandeck::umock;
using fandeck::test::Daemon;
using fandeck::test::json;

#define SKIP_UNLESS(why)                         \
  if (const std::string w = (why); !w.empty()) { \
    std::cout << "SKIP: " << w << '\n';          \
    return;                                      \
  }

namespace {

constexpr int W = 640, H = 400;  // run_daemon.h's [display]
const char* const run_traces[] = {"evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu",
                                  "evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu"};

// One line from `fd` (its receive timeout bounds the wait).
std::string first_line(int fd) {
  std::string line;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

// The control socket's gesture stream, read as it comes.
struct Subscription {
  int fd = -1;
  std::string pending;
  std::vector<json> gestures;
  explicit Subscription(const std::string& sock) : fd(test::connect_to(sock)) {
    REQUIRE(fd >= 0);
    REQUIRE(::write(fd, "subscribe\n", 10) == 10);
    // Not subscribed until the daemon says so: a gesture published before
    // it read the line goes to nobody (the trace's first taps did).
    REQUIRE(first_line(fd).find("\"subscribed\":true") != std::string::npos);
  }
  ~Subscription() { ::close(fd); }
  void drain(int ms = 0) {
    pollfd p{fd, POLLIN, 0};
    char buf[4096];
    while (::poll(&p, 1, ms) == 1) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n <= 0) return;
      pending.append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos; pending.erase(0, nl + 1)) {
        const json j = json::parse(pending.substr(0, nl), nullptr, false);
        if (j.is_object() && j.contains("type")) gestures.push_back(j);
      }
      ms = 0;
    }
  }
};

// `fandeck replay`'s pipeline in this process, for its gestures: the same
// Table, fed the decoded frames at their times, then on until at rest.
std::vector<json> replay_gestures(const Recording& rec) {
  Table table(table_options(default_config(), W, H));
  std::vector<json> out;
  table.on_gesture = [&](const Gesture& g) { out.push_back(json::parse(to_json(g, {W, H}).dump())); };
  const std::int64_t t0 = rec.events.front().t_us, t_end = rec.events.back().t_us;
  table.advance_to(t0);
  for (const TouchFrame& f : decode_all(rec.device, rec.events)) table.feed(f);
  for (std::int64_t t = t_end; t <= t_end + 60'000'000 && !(t > t_end && table.at_rest()); t += 16'666) table.advance_to(t);
  return out;
}

// `fandeck replay FILE --dump-state`: the fan at rest after the recording.
json replay_state(const Recording& rec, const std::string& config) {
  const std::filesystem::path base = std::filesystem::temp_directory_path() / ("fandeck-umock-run-" + std::to_string(getpid()));
  const std::string trace = base.string() + ".yml", out = base.string() + ".json";
  {
    std::ofstream file(trace);
    write_libinput_record(rec, file);
  }
  const std::string cmd = "SDL_VIDEODRIVER=offscreen " + std::string(FANDECK_BIN) + " replay " + trace +
                          " --headless --fast --until-rest --renderer cpu --size 640x400 --config " + config +
                          " --dump-state " + out + " >/dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(out);
  json j = json::parse(in, nullptr, false);
  std::filesystem::remove(out);
  std::filesystem::remove(trace);
  REQUIRE(j.is_object());
  return j["fan"];
}

bool near(const json& a, const json& b, double tolerance) {
  return std::abs(a.get<double>() - b.get<double>()) <= tolerance;
}

// The same fan within a pixel and half a degree; flags exactly.
bool same_blade(const json& a, const json& b) {
  for (const char* k : {"pivot", "tip"})
    if (!near(a[k][0], b[k][0], 1.0) || !near(a[k][1], b[k][1], 1.0)) return false;
  if (!near(a["angle_deg"], b["angle_deg"], 0.5)) return false;
  if (a.value("attached", true) != b.value("attached", true) || a.value("expanded", false) != b.value("expanded", false))
    return false;
  const json none = json::array();
  const json& ca = a.contains("children") ? a["children"] : none;
  const json& cb = b.contains("children") ? b["children"] : none;
  if (ca.size() != cb.size()) return false;
  for (std::size_t i = 0; i < ca.size(); ++i)
    if (!same_blade(ca[i], cb[i])) return false;
  return true;
}

// Where two fans' JSON first differ beyond the tolerances, for the report.
std::string first_difference(const json& a, const json& b, const std::string& at = "fan") {
  if (a.is_number() && b.is_number())
    return near(a, b, at.find("angle") != std::string::npos ? 0.5 : 1.0) ? "" : at + ": " + a.dump() + " vs " + b.dump();
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (it.key() == "label") continue;
      if (!b.contains(it.key())) return at + "." + it.key() + " missing";
      if (std::string d = first_difference(it.value(), b[it.key()], at + "." + it.key()); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) return at + ": " + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " entries";
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::string d = first_difference(a[i], b[i], at + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    return "";
  }
  return a == b ? "" : at + ": " + a.dump() + " vs " + b.dump();
}

bool same_fan(const json& a, const json& b) {
  if (a["locked"] != b["locked"] || a["grid"] != b["grid"] || !near(a["open"], b["open"], 0.01)) return false;
  if (!same_blade(a["cover"], b["cover"]) || a["blades"].size() != b["blades"].size()) return false;
  for (std::size_t i = 0; i < a["blades"].size(); ++i)
    if (!same_blade(a["blades"][i], b["blades"][i])) return false;
  return true;
}

// One trace through `fandeck run` with `touch` as its [touch] section.
void run_matches_replay(const std::string& name, const std::string& backend, int number) {
  const std::string path = std::string(FANDECK_TRACES) + "/" + name;
  INFO(name << " through " << backend);
  const Recording rec = read_recording(path);
  MockTouchscreen mock(rec.device, number);
  mock.plug();
  const std::string touch = backend == "libevdev" ? "backend = \"libevdev\"\ndevice = \"" + mock.node() + "\"\n"
                                                  : "backend = \"libinput\"\nseat = \"seat0\"\n";
  Daemon d("umock-" + backend, "[touch]\n" + touch);
  REQUIRE(d.ready);  // the source is open before the first frame, and READY=1 follows it
  Subscription sub(d.sock);
  // Stamped this far ahead of the clock: a reader slower than the recording
  // still gets each frame before the loop's clock passes its stamp, so the
  // timestamps decide, as in the replay.
  const std::int64_t span = rec.events.back().t_us - rec.events.front().t_us;
  mock.lead(span + 500'000);
  REQUIRE(mock.play(rec.events, [&] { sub.drain(); }));
  // Replayed as the device delivered it: the recording's times, unless the
  // writer fell behind under load and stamped the rest later (lead()).
  Recording delivered = rec;
  delivered.events = mock.delivered();
  const std::vector<json> want = replay_gestures(delivered);
  const json fan = replay_state(delivered, d.config);
  json last;
  const bool settled = d.wait_state([&](const json& live) {
    sub.drain();
    last = live;
    return sub.gestures.size() >= want.size() && same_fan(live, fan);
  }, 2000);
  INFO("live against replay: " << first_difference(last, fan) << "\n" << d.log_text() << test::ask(d.sock, "metrics"));
  CHECK(settled);
  REQUIRE(sub.gestures.size() == want.size());
  const double base_ms = static_cast<double>(mock.base_us()) / 1000.0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    INFO("gesture " << i << ": live " << sub.gestures[i].dump() << ", replay " << want[i].dump());
    CHECK(sub.gestures[i]["type"] == want[i]["type"]);
    CHECK(std::abs(sub.gestures[i]["t_ms"].get<double>() - base_ms - want[i]["t_ms"].get<double>()) <= 0.11);
    CHECK(near(sub.gestures[i]["x"], want[i]["x"], 1.0));
    CHECK(near(sub.gestures[i]["y"], want[i]["y"], 1.0));
  }
}

}  // namespace

// Under load (both cores busy) these once ended the one-drag trace with a
// blade degrees away from replay's. Two causes, both of a frame read after
// the loop's clock had passed its stamp, which the table can only apply at
// its own time: the mock, starved, wrote frames after their stamps (a
// kernel never does; lead() now restamps the rest as a kernel would), and
// Display::frame stepped the tables to a clock read after the sources were
// drained (it now draws them at the round's time).
TEST_CASE("fandeck run on a mocked touchscreen through libevdev gives replay's gestures and final fan state", "[run-live]") {
  SKIP_UNLESS(unavailable());
  int number = 40;
  for (const char* name : run_traces) run_matches_replay(name, "libevdev", number++);
}

TEST_CASE("fandeck run on a mocked touchscreen through libinput gives replay's gestures and final fan state", "[run-live]") {
  SKIP_UNLESS(unavailable());
  SKIP_UNLESS(no_udev_database());  // the seat must see a device present at its start
  int number = 44;
  for (const char* name : run_traces) run_matches_replay(name, "libinput", number++);
}
