// Fleet metrics: the Prometheus text format, read back strictly.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "daemon/metrics.h"
#include "tests/kiosk/prometheus_reader.h"

using namespace fandeck;
using fandeck::test::read_exposition;

TEST_CASE("the metrics read back strictly as Prometheus text and count what happened") {
  Metrics m(1'000'000);
  for (int i = 0; i < 3; ++i) m.touch_down();
  m.gesture(GestureType::tap);
  m.gesture(GestureType::tap);
  m.gesture(GestureType::flick);
  m.frame_presented(0.003);
  m.frame_presented(0.020);
  m.input_to_present(0.030);
  m.touchscreen_added();
  m.reload(true);
  m.reload(false);
  m.error("present");
  const auto e = read_exposition(m.exposition(11'500'000));
  CHECK(e.value("fandeck_touches_total") == 3);
  CHECK(e.value("fandeck_gestures_total{type=\"tap\"}") == 2);
  CHECK(e.value("fandeck_gestures_total{type=\"flick\"}") == 1);
  CHECK(e.value("fandeck_frames_presented_total") == 2);
  CHECK(e.types.at("fandeck_frame_seconds") == "histogram");
  CHECK(e.value("fandeck_frame_seconds_count") == 2);
  CHECK(e.value("fandeck_frame_seconds_bucket{le=\"0.004\"}") == 1);
  CHECK(e.value("fandeck_frame_seconds_sum") == Approx(0.023));
  CHECK(e.value("fandeck_input_to_present_seconds_bucket{le=\"0.033\"}") == 1);
  CHECK(e.value("fandeck_input_to_present_seconds_bucket{le=\"0.025\"}") == 0);
  CHECK(e.value("fandeck_touchscreens_added_total") == 1);
  CHECK(e.value("fandeck_touchscreens_removed_total") == 0);
  CHECK(e.value("fandeck_config_reloads_total{result=\"applied\"}") == 1);
  CHECK(e.value("fandeck_config_reloads_total{result=\"failed\"}") == 1);
  CHECK(e.value("fandeck_errors_total{kind=\"present\"}") == 1);
  CHECK(e.value("fandeck_uptime_seconds") == Approx(10.5));
  CHECK(e.value("fandeck_build_info{version=\"" FANDECK_TEST_VERSION "\"}") == 1);
}

TEST_CASE("the strict reader refuses what is not the text format") {
  using fandeck::test::read_exposition;
  CHECK_THROWS(read_exposition("# TYPE x_total counter\nx_total 1"));             // no final newline
  CHECK_THROWS(read_exposition("# TYPE x counter\nx 1\n"));                       // a counter not *_total
  CHECK_THROWS(read_exposition("# TYPE x_total counter\ny_total 1\n"));           // not the typed family
  CHECK_THROWS(read_exposition("# TYPE x_total counter\nx_total{a=b} 1\n"));      // unquoted label
  CHECK_THROWS(read_exposition("# TYPE x_total counter\nx_total one\n"));         // not a number
  CHECK_THROWS(read_exposition("# TYPE h histogram\nh_bucket{le=\"1\"} 2\nh_bucket{le=\"+Inf\"} 1\nh_sum 1\nh_count 1\n"));
  CHECK_NOTHROW(read_exposition("# HELP g a gauge\n# TYPE g gauge\ng{a=\"x\\\"y\"} -1.5e3\n"));
}

TEST_CASE("the metrics file is replaced whole, never written in place") {
  Metrics m(0);
  const std::string path = "/tmp/fandeck-metrics-" + std::to_string(::getpid()) + ".prom";
  std::ofstream(path) << "old\n";
  std::ifstream held(path);  // a reader that opened the old file keeps reading it
  std::string why;
  REQUIRE(m.write_file(path, 2'000'000, &why));
  std::string old;
  std::getline(held, old);
  CHECK(old == "old");
  std::ifstream now(path);
  std::stringstream s;
  s << now.rdbuf();
  CHECK(read_exposition(s.str()).value("fandeck_uptime_seconds") == 2);
  CHECK_FALSE(m.write_file("/nonexistent-dir/x.prom", 0, &why));
  CHECK_THAT(why, Catch::Contains("/nonexistent-dir/x.prom.tmp"));
  std::remove(path.c_str());
}
