// The whole pipeline (decoder -> recogniser -> binding -> fan) on the
// bundled tour (scene by scene: test_tour.cpp) and on the real traces, and `fandeck replay` end to end.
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

}  // namespace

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
