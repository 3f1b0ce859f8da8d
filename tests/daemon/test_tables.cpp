// Several tables in one `fandeck run`: two offscreen screens, each fed its
// own recording as a touchscreen, each fan ending as its recording replayed
// alone; a touchscreen no table names reaches no fan.
#include <unistd.h>

#include <cmath>

#include "run_daemon.h"
#include "trace_util.h"

using namespace fandeck::test;
using nlohmann::json;

namespace {

const std::string taps = trace("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu");  // "Atmel maXTouch Touchscreen"
const std::string tour = std::string(FANDECK_SOURCE_DIR) + "/daemon/data/tour.yml";  // "fandeck virtual tour panel"
const std::string other = trace("evemu-devices_ep0430m09_1finger-drag-up-down.evemu");  // "EP0430M09": no table's

// Table 1's own deck: three blades, not the demo deck's twelve.
const std::string own_deck = R"([catalogue]
title = "Right table"
[[catalogue.category]]
label = "Blues"
colour = "#1f4e9c"
[[catalogue.category]]
label = "Greens"
colour = "#2e8b57"
[[catalogue.category]]
label = "Greys"
colour = "#808080"
)";

// The same deck as table 1's own: [catalogue] becomes [table.catalogue].
std::string as_table_deck(std::string deck) {
  for (std::size_t at = 0; (at = deck.find("catalogue", at)) != std::string::npos; at += 15) deck.insert(at, "table.");
  return deck;
}

const std::string two_tables = R"(
[[table]]
output = 0
touchscreen.name_match = "Atmel"

[[table]]
output = 1
touchscreen.name_match = "tour panel"
)" + as_table_deck(own_deck);

// The fan a recording leaves on a 640x400 screen, replayed alone.
json replayed(const std::string& recording, const std::string& config_text) {
  const std::string base = "/tmp/fandeck-tables-" + std::to_string(::getpid());
  std::string config;
  if (!config_text.empty()) {
    config = " --config " + base + ".toml";
    std::ofstream(base + ".toml") << config_text;
  }
  const auto r = run(std::string(FANDECK_BIN) + " replay " + recording + config +
                     " --headless --fast --until-rest --size 640x400 --dump-state " + base + ".json");
  REQUIRE(r.status == 0);
  std::ifstream in(base + ".json");
  const json state = json::parse(in);
  std::remove((base + ".json").c_str());
  std::remove((base + ".toml").c_str());
  return state["fan"];
}

// Equal, numbers within `tol`: the fan's end state depends a little on
// where its clock is advanced between touches (a replay's 60 Hz frames, the
// run's touches), a few hundredths of a pixel on these recordings.
bool close(const json& a, const json& b, double tol = 0.5) {
  if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) <= tol;
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !close(*it, b[it.key()], tol)) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!close(a[i], b[i], tol)) return false;
    return true;
  }
  return a == b;
}

}  // namespace

TEST_CASE("two tables: each fan ends as its own recording replayed alone, and a touch reaches only its own table") {
  const json alone_taps = replayed(taps, ""), alone_tour = replayed(tour, own_deck);
  // The two recordings leave different fans: the taps leave the fan open
  // where it was, the tour (which locks and moves it, and re-orients it)
  // leaves it moved and turned; a table fed the other's touches would not end as
  // its own recording alone.
  auto apart = [](const json& a, const json& b) {
    return std::hypot(a["cover"]["pivot"][0].get<double>() - b["cover"]["pivot"][0].get<double>(),
                      a["cover"]["pivot"][1].get<double>() - b["cover"]["pivot"][1].get<double>());
  };
  CHECK(alone_taps["open"] == 1.0);
  CHECK(alone_tour["open"] == 1.0);
  CHECK(apart(alone_taps, alone_tour) > 40);
  CHECK(std::abs(std::remainder(alone_taps["cover"]["angle_deg"].get<double>() - alone_tour["cover"]["angle_deg"].get<double>(), 360.0)) > 10);

  Daemon d("tables", two_tables, {"--touch-recording", taps, "--touch-recording", tour, "--touch-recording", other});
  REQUIRE(d.ready);
  const bool both = d.wait_reply([&](const json& r) {
    return r["tables"].size() == 2 && close(r["tables"][0]["state"]["fan"], alone_taps) &&
           close(r["tables"][1]["state"]["fan"], alone_tour);
  });
  CHECK(both);
  const json reply = json::parse(ask(d.sock, "state"));
  REQUIRE(reply["tables"].size() == 2);
  // Table 0's fields stay where they were before there were several tables.
  CHECK(reply["state"] == reply["tables"][0]["state"]);
  CHECK(reply["tables"][0]["output"] == "0");
  CHECK(reply["tables"][1]["output"] == "1");
  CHECK(reply["tables"][0]["state"]["fan"]["blades"].size() == 12);  // the demo deck
  CHECK(reply["tables"][1]["state"]["fan"]["blades"].size() == 3);   // its own
  CHECK(reply["tables"][1]["state"]["fan"]["blades"][0]["label"] == "Blues");
  CHECK(reply["tables"][1]["mode"] == "live");
  CHECK_THAT(d.log_text(), Catch::Contains("EP0430M09 (" + other + ") matches no [[table]]; ignored"));
}

TEST_CASE("one table: every touchscreen is its own, whatever its name") {
  Daemon d("one-table", "[[table]]\ntouchscreen.name_match = \"no such panel\"\n", {"--touch-recording", taps});
  REQUIRE(d.ready);
  const json alone = replayed(taps, "");
  CHECK(d.wait_reply([&](const json& r) { return r["tables"].size() == 1 && close(r["state"]["fan"], alone); }));
}

TEST_CASE("full screen, a table whose output is not there or already shows another table stops the start, saying which") {
  const std::string base = "/tmp/fandeck-tables-start-" + std::to_string(::getpid());
  auto start = [&](const std::string& tables) {
    std::ofstream(base + ".toml") << "[display]\nfullscreen = true\nrenderer = \"cpu\"\n" << tables;
    return run("SDL_VIDEODRIVER=offscreen " + std::string(FANDECK_BIN) + " run --config " + base +
               ".toml --control " + base + ".sock --exit-after-ms 0");
  };
  // SDL's offscreen driver has one display, named "0".
  const auto missing = start("[[table]]\noutput = \"HDMI-A-9\"\n");
  CHECK(missing.status == 1);
  CHECK_THAT(missing.err, Catch::Contains("table 0: output \"HDMI-A-9\" is not connected (outputs: 0 "));
  const auto twice = start("[[table]]\noutput = 0\ntouchscreen.name_match = \"A\"\n"
                           "[[table]]\noutput = \"0\"\ntouchscreen.name_match = \"B\"\n");
  CHECK(twice.status == 1);
  CHECK_THAT(twice.err, Catch::Contains("table 1: display 0 already shows table 0"));
  const auto fine = start("[[table]]\noutput = 0\n");
  CHECK(fine.status == 0);
  std::remove((base + ".toml").c_str());
}

TEST_CASE("a reload reaches every table: each takes its own section's new catalogue") {
  Daemon d("tables-reload", two_tables);
  REQUIRE(d.ready);
  CHECK(json::parse(ask(d.sock, "state"))["tables"][1]["state"]["fan"]["blades"].size() == 3);
  std::string changed = two_tables;
  changed.replace(changed.find("label = \"Greys\"\ncolour = \"#808080\"\n"), 35, "label = \"Greys\"\ncolour = \"#808080\"\n"
                  "[[table.catalogue.category]]\nlabel = \"Reds\"\ncolour = \"#aa0000\"\n");
  std::ofstream(d.config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n" << changed;
  CHECK(ask(d.sock, "reload") == R"({"ok":true})");
  const json after = json::parse(ask(d.sock, "state"));
  CHECK(after["tables"][0]["state"]["fan"]["blades"].size() == 12);
  CHECK(after["tables"][1]["state"]["fan"]["blades"].size() == 4);
  CHECK(after["tables"][1]["state"]["fan"]["blades"][3]["label"] == "Reds");
}

TEST_CASE("table N before a control command acts on that table only") {
  Daemon d("tables-ctl", two_tables);
  REQUIRE(d.ready);
  CHECK(ask(d.sock, "table 1 grid on") == R"({"ok":true})");
  CHECK(d.wait_reply([](const json& r) {
    return r["tables"][1]["state"]["fan"]["grid"] == true && r["tables"][0]["state"]["fan"]["grid"] == false;
  }));
  CHECK(json::parse(ask(d.sock, "table 1 state"))["state"]["fan"]["grid"] == true);
  CHECK(json::parse(ask(d.sock, "state"))["state"]["fan"]["grid"] == false);
  CHECK_THAT(ask(d.sock, "table 2 open"), Catch::Contains("no table 2"));
}
