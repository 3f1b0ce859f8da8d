// The bundled tour, replayed by `fandeck replay` through the whole pipeline,
// walks the paper's scenes in order; scene 0 is its own recording, replayed
// with magic off. The scenes are found in `--trace-states`, so the test
// holds however the generator (tests/tools/make_tour.cpp) times them.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>

#include "json_lines.h"
#include "trace_util.h"

using fandeck::test::json_file;
using fandeck::test::json_lines;
using fandeck::test::run;
using Json = nlohmann::json;

namespace {

const std::string data = std::string(FANDECK_SOURCE_DIR) + "/daemon/data";

double wrapped(double deg) { return std::remainder(deg, 360.0); }
int detached(const Json& fan) {
  int n = 0;
  for (const Json& b : fan["blades"]) n += !b["attached"].get<bool>();
  return n;
}
bool bloomed(const Json& fan) {
  for (const Json& b : fan["blades"])
    if (b["expanded"].get<bool>()) return true;
  return false;
}
// Each blade's angle to the cover, degrees.
std::vector<double> to_cover(const Json& fan) {
  std::vector<double> r;
  for (const Json& b : fan["blades"])
    r.push_back(wrapped(b["angle_deg"].get<double>() - fan["cover"]["angle_deg"].get<double>()));
  return r;
}
// How uneven the open fan's neighbour gaps are (0: evenly spread).
double gap_spread(const Json& fan) {
  const auto a = to_cover(fan);
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 1; i < a.size(); ++i) lo = std::min(lo, a[i] - a[i - 1]), hi = std::max(hi, a[i] - a[i - 1]);
  return hi - lo;
}
double distance(const Json& p, const Json& q) {
  return std::hypot(p[0].get<double>() - q[0].get<double>(), p[1].get<double>() - q[1].get<double>());
}

std::vector<Json> trace(const std::string& recording, const std::string& extra = {}) {
  const std::string out = "/tmp/fandeck-tour-" + std::to_string(::getpid()) + ".jsonl";
  auto r = run(std::string(FANDECK_BIN) + " replay " + recording + " --headless --fast --fps 30 --trace-states " + out +
               extra);
  REQUIRE(r.status == 0);
  std::vector<Json> fans;
  for (Json& line : json_lines(out)) fans.push_back(std::move(line["fan"]));
  std::remove(out.c_str());
  return fans;
}

struct Scene {
  const char* what;
  std::function<bool(const Json&)> reached;
};

// The scenes in order: each must be reached after the one before it.
void walk(const std::vector<Json>& fans, const std::vector<Scene>& scenes) {
  std::size_t at = 0;
  for (const Scene& s : scenes) {
    INFO("scene: " << s.what);
    while (at < fans.size() && !s.reached(fans[at])) ++at;
    REQUIRE(at < fans.size());
  }
}

}  // namespace

TEST_CASE("the bundled tour, replayed through the whole pipeline, walks scenes 1 to 5 in order") {
  const std::vector<Json> fans = trace(data + "/tour.yml");
  REQUIRE(fans.size() > 30 * 30);
  const double home_angle = fans.front()["cover"]["angle_deg"].get<double>();
  std::vector<double> grouping, sub_start;
  Json locked_at;
  double let_go_angle = 0;
  Json folded_at;  // the fan before the tear: scene 4's jerk is measured from it
  auto cover_angle = [](const Json& f) { return f["cover"]["angle_deg"].get<double>(); };
  auto sub_gaps_spread = [](const Json& f, int c) {
    const Json& parent = f["blades"][c];
    double lo = 1e9, hi = -1e9, prev = 0;
    for (std::size_t j = 0; j < parent["children"].size(); ++j) {
      const double a = wrapped(parent["children"][j]["angle_deg"].get<double>() - parent["angle_deg"].get<double>());
      if (j > 0) lo = std::min(lo, a - prev), hi = std::max(hi, a - prev);
      prev = a;
    }
    return hi - lo;
  };
  walk(fans, {
      {"1: the fan rests open", [](const Json& f) { return f["open"] > 0.9; }},
      {"1: a tap on the cover closes it", [](const Json& f) { return f["open"] < 0.1; }},
      {"1: another opens it", [](const Json& f) { return f["open"] > 0.9; }},
      {"1: and closes it again", [](const Json& f) { return f["open"] < 0.1; }},
      {"1: a drag of the cover opens it, the cover turned away",
       [&](const Json& f) { return f["open"] > 0.9 && std::abs(wrapped(cover_angle(f) - home_angle)) > 10; }},
      {"2: leafed blades: the gaps are uneven", [](const Json& f) { return gap_spread(f) > 3 && !bloomed(f); }},
      {"2: a category blooms", [](const Json& f) { return bloomed(f); }},
      {"2: one of its sub-blades is leafed",
       [&](const Json& f) { return f["blades"][2]["expanded"] && sub_gaps_spread(f, 2) > 3; }},
      {"2: two fingers on the cover lock the fan", [&](const Json& f) {
         if (!f["locked"].get<bool>()) return false;
         locked_at = f;
         grouping = to_cover(f);
         return true;
       }},
      {"2: the locked fan moves, its blades kept where they were on it", [&](const Json& f) {
         if (!f["locked"].get<bool>()) return false;
         const auto now = to_cover(f);
         for (std::size_t i = 0; i < now.size(); ++i) CHECK(std::abs(wrapped(now[i] - grouping[i])) < 2);
         return distance(f["cover"]["pivot"], locked_at["cover"]["pivot"]) > 100;
       }},
      {"2: let go", [&](const Json& f) {
         let_go_angle = cover_angle(f);
         return !f["locked"].get<bool>();
       }},
      {"3: a double tap re-orients the whole fan",
       [&](const Json& f) { return std::abs(wrapped(cover_angle(f) - let_go_angle)) > 10 && detached(f) == 0; }},
      {"3: a tap folds the bloom", [&](const Json& f) {
         folded_at = f;
         return !bloomed(f);
       }},
      // The paper's small jerk: the rivet moves at most 30 px while the blade
      // is torn off with the cover held, and until the blade is back.
      {"4: blade 10 is torn off", [&](const Json& f) {
         CHECK(distance(f["cover"]["pivot"], folded_at["cover"]["pivot"]) <= 30);
         return detached(f) == 1 && !f["blades"][10]["attached"];
       }},
      {"4: carried back by hand, it is on the ring again", [&](const Json& f) {
         CHECK(distance(f["cover"]["pivot"], folded_at["cover"]["pivot"]) <= 30);
         return detached(f) == 0;
       }},
      {"4: torn off again", [](const Json& f) { return detached(f) == 1 && !f["blades"][10]["attached"]; }},
      {"4: tossed back, the lucky shot docks it", [](const Json& f) { return detached(f) == 0; }},
      {"5: a long press flies the blades into the grid", [](const Json& f) { return f["grid"].get<bool>(); }},
      {"5: another flies them back", [](const Json& f) { return !f["grid"].get<bool>() && detached(f) == 0; }},
      {"5: the grouped fan blooms a category", [](const Json& f) { return bloomed(f); }},
  });
  const Json& end = fans.back();
  CHECK(bloomed(end));
  CHECK_FALSE(end["grid"].get<bool>());
  CHECK_FALSE(end["locked"].get<bool>());
  CHECK(detached(end) == 0);
}

namespace {
std::string magic_off_config() {
  const std::string path = "/tmp/fandeck-magic-off-" + std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << "[fan]\nmagic = false\n";
  return path;
}
}  // namespace

TEST_CASE("the scene-0 recording, replayed with magic off, leafs a blade and is never locked or in the grid") {
  const std::string config = magic_off_config();
  const std::vector<Json> fans = trace(data + "/tour-scene0.yml", " --config " + config);
  std::remove(config.c_str());
  REQUIRE(fans.size() > 30 * 4);
  const double start = fans.front()["blades"][6]["angle_deg"].get<double>();
  double turned = 0;
  for (const Json& f : fans) {
    CHECK_FALSE(f["locked"].get<bool>());
    CHECK_FALSE(f["grid"].get<bool>());
    turned = std::max(turned, std::abs(wrapped(f["blades"][6]["angle_deg"].get<double>() - start)));
  }
  CHECK(turned > 20);
}

// Scene 0 as the paper has it: with magic off blades pass each other on the
// rivet and a tap on the cover is only a touch.
TEST_CASE("scene 0 with magic off: the leafed blade passes its neighbour and a tap does not close the fan") {
  const std::string config = magic_off_config();
  const std::vector<Json> fans = trace(data + "/tour-scene0.yml", " --config " + config);
  std::remove(config.c_str());
  bool passed = false;
  double least_open = 1;
  for (const Json& f : fans) {
    const auto a = to_cover(f);
    passed = passed || a[6] > a[7];
    least_open = std::min(least_open, f["open"].get<double>());
  }
  CHECK(passed);
  CHECK(least_open > 0.9);
}

TEST_CASE("the same recording ends in the same state at any replay frame rate") {
  const std::string out = "/tmp/fandeck-fps-" + std::to_string(::getpid());
  std::vector<Json> ends;
  for (int fps : {7, 30, 125}) {
    auto r = run(std::string(FANDECK_BIN) + " replay " + data + "/tour.yml --headless --fast --fps " +
                 std::to_string(fps) + " --dump-state " + out + ".json");
    REQUIRE(r.status == 0);
    ends.push_back(json_file(out + ".json")["fan"]);
  }
  std::remove((out + ".json").c_str());
  CHECK(ends[0] == ends[1]);
  CHECK(ends[1] == ends[2]);
}
