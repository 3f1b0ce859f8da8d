// `fandeck replay --trace-states`: the fan's state at every frame, as JSON lines.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>

#include "daemon/recording.h"
#include "json_lines.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;
using fandeck::test::trace;

using fandeck::test::json_file;
using fandeck::test::json_lines;

TEST_CASE("replay --trace-states writes the --dump-state fan at every frame on the recording's clock") {
  const std::string bin = FANDECK_BIN, out = "/tmp/fandeck-trace-states-" + std::to_string(::getpid());
  const std::string file = trace("evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu");
  const Recording rec = read_recording(file);
  REQUIRE(rec.events.size() > 2);
  const double duration_s = static_cast<double>(rec.events.back().t_us - rec.events.front().t_us) / 1e6;
  REQUIRE(duration_s > 1);
  for (int fps : {60, 30}) {
    INFO("fps " << fps);
    const std::string args = " replay " + file + " --headless --fast --fps " + std::to_string(fps);
    auto r = run(bin + args + " --trace-states " + out + ".jsonl --dump-state " + out + ".json");
    REQUIRE(r.status == 0);
    const auto lines = json_lines(out + ".jsonl");
    const nlohmann::json final_state = json_file(out + ".json");
    // One line per frame from the first event to the last (the last is the end itself).
    CHECK(std::abs(static_cast<double>(lines.size()) - (duration_s * fps + 1)) <= 1.5);
    REQUIRE(lines.size() > 10);
    CHECK(lines.front()["t_ms"] == 0);
    for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
      INFO("line " << i);
      CHECK(lines[i]["t_ms"].get<double>() == Approx(1000.0 * static_cast<double>(i) / fps).margin(0.002));
    }
    const double last_step = lines.back()["t_ms"].get<double>() - lines[lines.size() - 2]["t_ms"].get<double>();
    CHECK(last_step > 0);
    CHECK(last_step <= 1000.0 / fps + 0.002);
    CHECK(lines.back()["t_ms"].get<double>() == Approx(duration_s * 1000).margin(0.002));
    for (const auto& line : lines) {
      REQUIRE(line.size() == 2);
      REQUIRE(line["fan"].contains("blades"));
    }
    CHECK(lines.back()["fan"] == final_state["fan"]);
    CHECK(lines.front()["fan"] != final_state["fan"]);  // the drag moved something
  }
  std::remove((out + ".jsonl").c_str());
  std::remove((out + ".json").c_str());
}

TEST_CASE("replay --trace-states into a folder that does not exist fails saying where") {
  const std::string bin = FANDECK_BIN;
  auto r = run(bin + " replay " + trace("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu") +
               " --headless --fast --trace-states /nonexistent/dir/x.jsonl");
  CHECK(r.status == 1);
  CHECK(r.err == "/nonexistent/dir/x.jsonl: cannot write\n");
}
