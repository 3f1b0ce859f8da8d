// `fandeck run` headless (SDL's offscreen driver), driven through its
// control socket: good, bad, oversized and stalled clients, SIGHUP with a
// bad file, and a clean exit on SIGTERM.
#include "run_daemon.h"
#include "tests/kiosk/prometheus_reader.h"
#include "trace_util.h"

using namespace fandeck::test;
using nlohmann::json;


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
  // Scene 0 and back: the reply says which is on; scene 0 has no lock.
  CHECK(ask(d.sock, "magic off") == R"({"magic":false,"ok":true})");
  CHECK_THAT(ask(d.sock, "lock on"), Catch::Contains(R"("ok":false)"));
  CHECK(ask(d.sock, "magic on") == R"({"magic":true,"ok":true})");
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
  CHECK(read_line(big) == R"({"error":"command longer than 4096 bytes","ok":false})");
  char c;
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
