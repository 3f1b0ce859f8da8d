// A reload keeps the fan: the Table keeps its Fan when the fan's settings
// are unchanged, and carries its state into a new one when they are not;
// through the daemon, `ctl reload` keeps the lock, the grid and the blades,
// and a bad file keeps everything.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>

#include <glm/geometric.hpp>

#include "tests/physics/fan_angles.h"
#include "daemon/config.h"
#include "daemon/settings.h"
#include "daemon/table.h"
#include "run_daemon.h"

using namespace fandeck;
using nlohmann::json;

namespace {

// A table a visitor used: locked, blade 2 bloomed, at rest.
void visit(Table& t) {
  t.advance_to(1'000'000);
  REQUIRE(t.fan().set_lock(true, t.fan_now_us()));
  t.fan().tap({Part::Kind::blade, 2}, t.fan_now_us());
  t.poke();
  for (std::int64_t s = 1; s <= 40 && !t.at_rest(); ++s) t.advance_to(1'000'000 + s * 100'000);
  REQUIRE(t.at_rest());
}

using test::angles;
using test::worst_turn;

std::map<std::string, float> angles(const json& fan) {
  std::map<std::string, float> m;
  for (const json& b : fan["blades"]) m[b["label"].get<std::string>()] = b["angle_deg"].get<float>();
  return m;
}

}  // namespace

TEST_CASE("a reload with the same fan settings keeps the fan bit for bit, however the gestures changed") {
  const TableOptions o = table_options(default_config(), 1920, 1080);
  Table reloaded(o), twin(o);
  visit(reloaded), visit(twin);
  const Fan* before = &reloaded.fan();
  Config changed = default_config();
  changed.gestures.long_press_ms += 200;
  changed.kiosk.attract_after_s = 30;
  reloaded.reconfigure(table_options(changed, 1920, 1080));
  CHECK(&reloaded.fan() == before);  // not rebuilt
  CHECK(reloaded.options().gestures.long_press_ms == o.gestures.long_press_ms + 200);
  reloaded.reconfigure(table_options(changed, 1920, 1080));  // nothing changed at all
  CHECK(&reloaded.fan() == before);
  CHECK(reloaded.fan().world().hash() == twin.fan().world().hash());
  // And it goes on as if there had been no reload.
  for (Table* t : {&reloaded, &twin}) {
    t->fan().tap({Part::Kind::cover}, t->fan_now_us());
    t->poke();
    t->advance_to(6'000'000);
  }
  CHECK(reloaded.fan().world().hash() == twin.fan().world().hash());
  CHECK(reloaded.snapshot().open == twin.snapshot().open);
}

TEST_CASE("a reload with a blade more keeps every other blade's angle, the lock and the bloom") {
  Config c = default_config();
  Table t(table_options(c, 1920, 1080));
  visit(t);
  const FanSnapshot before = t.snapshot();
  c.catalogue.categories.push_back(Category{"Teal", {0, 128, 128}, {}});
  t.reconfigure(table_options(c, 1920, 1080));
  const std::int64_t t0 = t.now_us();
  CHECK(worst_turn(angles(before), angles(t.snapshot())) < 0.01f);  // the first frame after it
  for (std::int64_t s = 1; s <= 60 && !t.at_rest(); ++s) t.advance_to(t0 + s * 100'000);
  REQUIRE(t.at_rest());
  const FanSnapshot after = t.snapshot();
  CHECK(after.blades.size() == 13);
  CHECK(worst_turn(angles(before), angles(after)) < 0.5f);
  CHECK(after.locked);
  CHECK(after.open == before.open);
  CHECK(after.blades[2].expanded);
  CHECK(after.blades[12].attached);
}

TEST_CASE("a reload for a bigger screen flies the fan to its new layout, never jumping") {
  const Config c = default_config();
  Table t(table_options(c, 1280, 720));
  visit(t);
  const FanSnapshot before = t.snapshot();
  const TableOptions big = table_options(c, 1920, 1080);
  t.reconfigure(big);
  const std::int64_t t0 = t.now_us();
  FanSnapshot last = t.snapshot();
  CHECK(glm::length(last.cover.tip - before.cover.tip) < 0.01f);
  float worst = 0;
  for (int k = 1; k <= 120; ++k) {
    t.advance_to(t0 + k * 1'000'000 / 60);
    const FanSnapshot now = t.snapshot();
    for (std::size_t i = 0; i < now.blades.size(); ++i)
      worst = std::max({worst, glm::length(now.blades[i].tip - last.blades[i].tip), glm::length(now.cover.tip - last.cover.tip)});
    last = now;
  }
  for (std::int64_t s = 1; s <= 60 && !t.at_rest(); ++s) t.advance_to(t0 + 2'000'000 + s * 100'000);
  const FanSnapshot after = t.snapshot();
  // The tips go up to ~600 px: no frame moves anything a sixteenth of that
  // (a smooth flight over 0.8 s peaks near a thirtieth; a jump is all of it).
  float way = glm::length(after.cover.tip - before.cover.tip);
  for (std::size_t i = 0; i < after.blades.size(); ++i) way = std::max(way, glm::length(after.blades[i].tip - before.blades[i].tip));
  CHECK(way > 400);
  CHECK(worst < way / 16);
  CHECK(glm::length(after.cover.pivot - big.fan.ring) < 1.0f);
  CHECK(glm::length(after.cover.tip - after.cover.pivot) == Approx(big.fan.blade_length).margin(1));
  CHECK(after.locked);
}

TEST_CASE("ctl reload keeps the fan's lock, grid and blades, lays an added blade in, flies a removed one out, and a bad file by ctl or SIGHUP keeps all") {
  const std::string deck = "[catalogue]\ntitle = \"Deck\"\n";
  auto blade = [](const std::string& label) { return "[[catalogue.category]]\nlabel = \"" + label + "\"\ncolour = \"#1f4e9c\"\n"; };
  const std::string three = deck + blade("Blues") + blade("Greens") + blade("Greys");
  fandeck::test::Daemon d("reload-keeps", three);
  REQUIRE(d.ready);
  auto write = [&](const std::string& text) {
    std::ofstream(d.config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n" << text;
  };
  auto fan = [&] { return json::parse(fandeck::test::ask(d.sock, "state"))["state"]["fan"]; };
  auto resting = [&](std::size_t blades) {
    return [blades](const json& r) {
      const json& f = r["state"]["fan"];
      return r["tables"][0].value("at_rest", false) && f["blades"].size() == blades && !f.contains("leaving") &&
             std::all_of(f["blades"].begin(), f["blades"].end(), [](const json& b) { return b["attached"] == true; });
    };
  };
  REQUIRE(fandeck::test::ask(d.sock, "lock on") == R"({"ok":true})");
  const json before = fan();
  REQUIRE(before["locked"] == true);

  write(three + blade("Reds"));
  CHECK(fandeck::test::ask(d.sock, "reload") == R"({"ok":true})");
  CHECK(worst_turn(angles(before), angles(fan())) < 0.5f);
  REQUIRE(d.wait_reply(resting(4)));
  json now = fan();
  CHECK(now["locked"] == true);
  CHECK(now["open"] == before["open"]);
  CHECK(now["blades"][3]["label"] == "Reds");
  CHECK(worst_turn(angles(before), angles(now)) < 0.5f);

  REQUIRE(fandeck::test::ask(d.sock, "grid on") == R"({"ok":true})");
  REQUIRE(d.wait_reply([](const json& r) { return r["state"]["fan"]["grid"] == true && r["tables"][0].value("at_rest", false); }));
  write(deck + blade("Blues") + blade("Greys") + blade("Reds"));
  CHECK(fandeck::test::ask(d.sock, "reload") == R"({"ok":true})");
  now = fan();
  CHECK(now["grid"] == true);
  CHECK(now["blades"].size() == 3);
  CHECK(now["blades"][1]["label"] == "Greys");
  CHECK(d.wait_reply([](const json& r) { return r["state"]["fan"]["grid"] == true && !r["state"]["fan"].contains("leaving"); }));

  // A bad file: nothing changes, not even the time the fan has run.
  const json kept = fan();
  write("[fan]\nlock_stiffness = \"hard\"\n");
  CHECK_THAT(fandeck::test::ask(d.sock, "reload"), Catch::Contains(R"("ok":false)"));
  now = fan();
  CHECK(now["grid"] == true);
  CHECK(now["locked"] == true);
  CHECK(now["blades"].size() == 3);
  CHECK(worst_turn(angles(kept), angles(now)) < 0.5f);
  // The same by SIGHUP (systemctl reload).
  kill(d.pid, SIGHUP);
  CHECK(d.notify->wait_for("RELOADING=1"));
  CHECK(d.notify->wait_for("READY=1"));
  now = fan();
  CHECK(now["grid"] == true);
  CHECK(now["locked"] == true);
  CHECK(now["blades"].size() == 3);
  CHECK(worst_turn(angles(kept), angles(now)) < 0.5f);
}

TEST_CASE("a reload during the attract loop ends its pass as leaving it does: the fan back home, at rest, no recorded finger left") {
  fandeck::test::Daemon d("reload-attract", "[kiosk]\nattract_after_s = 1.0\n");
  REQUIRE(d.ready);
  const json home = json::parse(fandeck::test::ask(d.sock, "state"));
  REQUIRE(home["tables"][0]["mode"] == "live");
  // Playing the tour, which moves and turns the fan.
  REQUIRE(d.wait_reply([](const json& r) { return r["tables"][0]["mode"] == "attract" && r["tables"][0]["at_rest"] == false; }));
  std::ofstream(d.config) << "[display]\nwidth = 640\nheight = 400\nfullscreen = false\n[kiosk]\nattract_after_s = 0.0\n";
  REQUIRE(fandeck::test::ask(d.sock, "reload") == R"({"ok":true})");
  REQUIRE(d.wait_reply([](const json& r) { return r["tables"][0]["mode"] == "live" && r["tables"][0]["at_rest"] == true; }));
  const json now = json::parse(fandeck::test::ask(d.sock, "state"))["state"]["fan"];
  CHECK(now["cover"] == home["state"]["fan"]["cover"]);
  CHECK(angles(now) == angles(home["state"]["fan"]));
}
