// `fandeck frames --device/--seat` and `fandeck record` on mocked devices,
// run as the integrator runs them: a child process, ended by the device's
// removal, a signal or --seconds.
#include <signal.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "daemon/mt_decoder.h"
#include "tests/umock/child.h"
#include "tests/umock/live_frames.h"

using namespace fandeck;
using namespace fandeck::umock;

#define SKIP_UNLESS(why)                           \
  if (const std::string w = (why); !w.empty()) {   \
    std::cout << "SKIP: " << w << '\n';            \
    return;                                        \
  }

namespace {

std::vector<TouchFrame> relative(std::vector<TouchFrame> frames, std::int64_t base) {
  for (TouchFrame& f : frames) f.t_us -= base;
  return frames;
}

Recording trace(const std::string& name) { return read_recording(std::string(FANDECK_TRACES) + "/" + name); }

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("fandeck-umock-") + std::to_string(getpid()) + "-" + name)).string();
}

}  // namespace

TEST_CASE("fandeck frames --device prints the file's frames live for every real trace and stops when the device is removed") {
  SKIP_UNLESS(unavailable());
  for (const Trace& t : traces()) {
    if (t.path.find("/synthetic/") != std::string::npos) continue;
    INFO(t.path);
    Recording rec = read(t);
    MockTouchscreen mock(rec.device, 6);
    mock.plug();
    Child child({"frames", "--device", mock.node()});
    REQUIRE(child.wait_for("fandeck frames: reading"));
    REQUIRE(mock.play(rec.events, [&] { child.drain(); }));
    mock.unplug();
    CHECK(child.finish() == 0);
    CHECK(child.err().find("the device was removed") != std::string::npos);
    const auto live = relative(parse_frames(child.out()), mock.base_us());
    const auto file = parse_frames(test_file_frames(t));
    CHECK(differ(touches(live), touches(file), 0) == "");
    REQUIRE(live.size() == file.size());
    for (std::size_t i = 0; i < live.size(); ++i) CHECK(live[i].t_us == file[i].t_us);
  }
}

TEST_CASE("fandeck frames --seat prints a hot-plugged touchscreen's frames and stops on SIGTERM without a libinput client bug") {
  SKIP_UNLESS(unavailable());
  Recording rec = trace("evemu-devices_atmel-maxtouch_4finger-drag-down.evemu");
  Child child({"frames", "--seat", "seat0"});
  REQUIRE(child.wait_for("listening on seat seat0"));  // its udev monitor is there: plug
  MockTouchscreen mock(rec.device, 7);
  mock.plug();
  const bool ready = child.wait_for("fandeck frames: reading libinput seat0, ");
  if (!ready) { child.signal(SIGTERM); child.finish(); }
  INFO(child.err());
  REQUIRE(ready);
  REQUIRE(mock.play(rec.events, [&] { child.drain(); }));
  child.signal(SIGTERM);
  CHECK(child.finish() == 0);
  CHECK(child.err().find("client bug: Invalid event type") == std::string::npos);
  CHECK(differ(touches(parse_frames(child.out())), touches(decode_all(rec.device, rec.events)), 1) == "");
}

TEST_CASE("fandeck frames --seat sees a touchscreen that was there before it started") {
  SKIP_UNLESS(unavailable());
  SKIP_UNLESS(no_udev_database());
  Recording rec = trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  MockTouchscreen mock(rec.device, 8);
  mock.plug();
  Child child({"frames", "--seat", "seat0"});
  const bool ready = child.wait_for("fandeck frames: reading libinput seat0, ");
  if (!ready) { child.signal(SIGTERM); child.finish(); }
  INFO(child.err());
  REQUIRE(ready);
  REQUIRE(mock.play(rec.events, [&] { child.drain(); }));
  child.signal(SIGINT);
  CHECK(child.finish() == 0);
  CHECK(differ(touches(parse_frames(child.out())), touches(decode_all(rec.device, rec.events)), 1) == "");
}

TEST_CASE("fandeck frames --device stops by itself after --seconds") {
  SKIP_UNLESS(unavailable());
  Recording rec = trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  MockTouchscreen mock(rec.device, 9);
  mock.plug();
  Child child({"frames", "--device", mock.node(), "--seconds", "0.2"});
  CHECK(child.finish() == 0);
  CHECK(child.out().empty());
}

TEST_CASE("fandeck record --device writes a libinput record file on SIGINT that replays to the frames the device sent") {
  SKIP_UNLESS(unavailable());
  for (const char* name : {"evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu", "evemu-devices_dell-canvas-touch_multi.evemu"}) {
    INFO(name);
    Recording rec = trace(name);
    MockTouchscreen mock(rec.device, 10);
    mock.plug();
    const std::string out = temp_path("record.yml");
    Child child({"record", "--device", mock.node(), "-o", out});
    REQUIRE(child.wait_for("fandeck record: recording"));
    REQUIRE(mock.play(rec.events, [&] { child.drain(); }));
    child.signal(SIGINT);
    const int rc = child.finish();
    INFO(child.err());
    REQUIRE(rc == 0);
    Recording back = read_recording(out);
    CHECK(back.format == RecordingFormat::libinput_record);
    CHECK(back.device.name == rec.device.name);
    const auto want = decode_all(rec.device, rec.events);
    const auto got = decode_all(back.device, back.events);
    CHECK(differ(touches(got), touches(want), 0) == "");
    REQUIRE(got.size() == want.size());
    for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i].t_us - got[0].t_us == want[i].t_us - want[0].t_us);
    // libinput's own tools read it too.
    const std::string peer = "/usr/libexec/libinput/libinput-analyze-touch-down-state";
    if (std::filesystem::exists(peer)) CHECK(std::system(("env -u LD_PRELOAD -u UMOCKDEV_DIR /usr/bin/python3 " + peer + " " + out + " >/dev/null 2>&1").c_str()) == 0);
    std::filesystem::remove(out);
  }
}

TEST_CASE("fandeck record --seat records the seat's touchscreen until SIGTERM") {
  SKIP_UNLESS(unavailable());
  Recording rec = trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  const std::string out = temp_path("seat.yml");
  Child child({"record", "--seat", "seat0", "-o", out});
  REQUIRE(child.wait_for("listening on seat seat0"));
  MockTouchscreen mock(rec.device, 11);
  mock.plug();
  REQUIRE(child.wait_for("fandeck record: recording"));
  REQUIRE(mock.play(rec.events, [&] { child.drain(); }));
  child.signal(SIGTERM);
  REQUIRE(child.finish() == 0);
  const Recording back = read_recording(out);
  CHECK(differ(touches(decode_all(back.device, back.events)), touches(decode_all(rec.device, rec.events)), 0) == "");
  std::filesystem::remove(out);
}

TEST_CASE("fandeck devices shows the table each touchscreen maps to, and none for a touchscreen no table names") {
  SKIP_UNLESS(unavailable());
  SKIP_UNLESS(no_udev_database());
  Recording atmel = trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  Recording ep = trace("evemu-devices_ep0430m09_2finger-scroll-down.evemu");
  Recording dell = trace("evemu-devices_dell-canvas-touch_multi.evemu");
  MockTouchscreen a(atmel.device, 8), b(ep.device, 9), c(dell.device, 10);
  a.plug();
  b.plug();
  c.plug();
  const std::string config = temp_path("tables.toml");
  std::ofstream(config) << "[[table]]\noutput = 0\ntouchscreen.name_match = \"Atmel\"\n"
                        << "[[table]]\noutput = 1\ntouchscreen.device = \"" << b.node() << "\"\n";
  Child child({"devices", "--config", config});
  const int status = child.finish();
  INFO(child.out() << child.err());
  REQUIRE(status == 0);
  std::map<std::string, nlohmann::json> table_of;  // by name
  std::istringstream lines(child.out());
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    table_of[j["name"].get<std::string>()] = j["table"];
  }
  CHECK(table_of[atmel.device.name] == 0);
  CHECK(table_of[ep.device.name] == 1);
  REQUIRE(table_of.count(dell.device.name));
  CHECK(table_of[dell.device.name].is_null());
  std::remove(config.c_str());
}
