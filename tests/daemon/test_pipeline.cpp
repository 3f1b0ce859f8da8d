// The whole pipeline (decoder -> recogniser -> binding -> fan) on the
// bundled tour and on the real traces, and `fandeck replay` end to end.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "daemon/config.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "tests/tools/touch_panel.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;
using fandeck::test::trace;

namespace {

const std::string tour = std::string(FANDECK_SOURCE_DIR) + "/daemon/data/tour.yml";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int detached(const FanSnapshot& s) {
  int n = 0;
  for (auto& b : s.blades) n += !b.attached;
  return n;
}

}  // namespace

TEST_CASE("the bundled tour does what it says, scene by scene") {
  Recording rec = read_recording(tour);
  REQUIRE_FALSE(rec.damage);
  auto frames = decode_all(rec.device, rec.events);
  Table table(table_options(default_config(), 1920, 1080));
  std::size_t next = 0;
  auto at = [&](std::int64_t ms) {  // recording time (the first touch is at 0)
    while (next < frames.size() && frames[next].t_us <= ms * 1000) table.feed(frames[next++]);
    table.advance_to(ms * 1000);
    return table.snapshot();
  };
  // Scene ends as fandeck-make-tour prints them, less its 800 ms lead-in
  // and 40 ms (the next scene's first touch comes at the printed time).
  CHECK(at(1456).open < 0.1f);  // tapped the cover: closed
  CHECK(at(3152).open > 0.9f);  // and open again
  FanSnapshot s = at(7104);     // tapped blade 3: bloom
  CHECK(s.blades[3].expanded);
  const glm::vec2 cover0 = s.cover.pivot;
  s = at(8808);                 // two fingers moved and turned the locked fan
  CHECK(s.locked);
  CHECK(glm::length(s.cover.pivot - cover0) > 100);
  s = at(10300);                // let go
  CHECK_FALSE(s.locked);
  CHECK_FALSE(at(11504).blades[3].expanded);  // tapped blade 3 again: fold
  s = at(13320);                // pulled blade 9 off while holding the cover
  CHECK_FALSE(s.blades[9].attached);
  CHECK(detached(s) == 1);
  s = at(15472);                // flicked back: the lucky shot docked it
  CHECK(s.blades[9].attached);
  CHECK(at(18880).grid);        // long press on the cover: the grid
  s = at(22288);                // and back
  CHECK_FALSE(s.grid);
  CHECK(detached(s) == 0);
  for (int i = 0; i < 400 && !table.at_rest(); ++i) table.advance_to(table.now_us() + 50'000);
  CHECK(table.at_rest());       // and then it rests: the daemon may idle
}

TEST_CASE("fandeck replay: the same state and the same pixels at any speed") {
  const std::string bin = FANDECK_BIN, out = "/tmp/fandeck-replay-" + std::to_string(::getpid());
  auto a = run(bin + " replay " + tour + " --headless --fast --dump-state " + out + "-a.json --screenshot " + out + "-a.png");
  auto b = run(bin + " replay " + tour + " --headless --speed 40 --dump-state " + out + "-b.json --screenshot " + out + "-b.png");
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  const std::string ja = slurp(out + "-a.json"), pa = slurp(out + "-a.png");
  CHECK(ja.rfind(R"({"t_ms":)", 0) == 0);
  CHECK_THAT(ja, Catch::Contains(R"("fan":{"open":)") && Catch::Contains(R"("cover":{"pivot":[)") &&
                     Catch::Contains(R"("label":"Reds")") && Catch::Contains(R"("children":[)"));
  CHECK(ja == slurp(out + "-b.json"));
  CHECK(pa.size() > 10000);
  CHECK(pa == slurp(out + "-b.png"));
  for (const char* x : {"-a.json", "-b.json", "-a.png", "-b.png"}) std::remove((out + x).c_str());
}

TEST_CASE("fandeck replay on every real trace: to the last event, the same at two speeds") {
  const std::string bin = FANDECK_BIN, out = "/tmp/fandeck-trace-" + std::to_string(::getpid());
  const std::pair<const char*, const char*> files[] = {
      {"evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu", nullptr},
      {"evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu", nullptr},
      {"evemu-devices_atmel-maxtouch_2finger-touch-release.evemu", nullptr},
      {"evemu-devices_atmel-maxtouch_4finger-drag-down.evemu", nullptr},
      {"evemu-devices_dell-canvas-touch_multi.evemu", nullptr},
      {"evemu-devices_ep0430m09_1finger-drag-up-down.evemu", nullptr},
      {"evemu-devices_ep0430m09_2finger-scroll-down.evemu", nullptr},
      {"evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events", "evemu-devices_ntrig-multitouch.desc"},
  };
  for (auto [file, desc] : files) {
    INFO(file);
    const std::string args = " replay " + trace(file) + (desc ? " --desc " + trace(desc) : std::string()) + " --headless";
    auto a = run(bin + args + " --fast --dump-state " + out + "-a.json");
    auto b = run(bin + args + " --speed 25 --dump-state " + out + "-b.json");
    REQUIRE(a.status == 0);
    REQUIRE(b.status == 0);
    const std::string ja = slurp(out + "-a.json");
    CHECK(ja == slurp(out + "-b.json"));
    Recording rec = read_recording(trace(file), desc ? trace(desc) : std::string());
    const double span_ms = static_cast<double>(rec.events.back().t_us - rec.events.front().t_us) / 1000.0;
    char want[64];
    std::snprintf(want, sizeof want, R"({"t_ms":%.1f,)", std::round(span_ms * 10) / 10);
    CHECK(ja.rfind(want, 0) == 0);
  }
  std::remove((out + "-a.json").c_str());
  std::remove((out + "-b.json").c_str());
}

TEST_CASE("fandeck replay: bad input is reported, not crashed on") {
  const std::string bin = FANDECK_BIN;
  auto bad = run(bin + " replay " + trace("synthetic/bad-header.evemu") + " --headless --fast");
  CHECK(bad.status == 2);
  CHECK(bad.err == trace("synthetic/bad-header.evemu") + ":111: bad maximum 'seven'\n");
  auto size = run(bin + " replay " + tour + " --headless --fast --size 10x");
  CHECK(size.status == 2);
  CHECK(run(bin + " replay " + tour + " --headless --fast --dump-state /nonexistent/dir/x.json").status == 1);
}
