// [[table]] sections: what they read, and which table a touchscreen maps to.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "daemon/config.h"
#include "daemon/run_tables.h"
#include "daemon/touchscreen_route.h"

using namespace fandeck;

namespace {

Config parsed(const std::string& text) {
  const ConfigLoad l = parse_config(text, "t.toml");
  INFO(l.error);
  REQUIRE(l);
  return *l.config;
}

const char* two_tables = R"(
[display]
rotation = 180
[touch]
calibration = [1, 0, 0, 0, 1, 0]

[[table]]
output = "HDMI-A-1"
[table.touchscreen]
name_match = "ILITEK"
id_path = "pci-0000:00:14.0-usb-0:3:1.0"

[[table]]
output = 1
rotation = 90
[table.touchscreen]
device = "/dev/input/event7"
calibration = [-1, 0, 1, 0, 1, 0]
[table.catalogue]
title = "Right"
[[table.catalogue.category]]
label = "Blues"
colour = "#1f4e9c"
)";

}  // namespace

TEST_CASE("[[table]] sections read their output, touchscreen, rotation, calibration and catalogue") {
  const Config c = parsed(two_tables);
  REQUIRE(c.tables.size() == 2);
  CHECK(c.tables[0].output == "HDMI-A-1");
  CHECK(c.tables[0].name_match == "ILITEK");
  CHECK(c.tables[0].id_path == "pci-0000:00:14.0-usb-0:3:1.0");
  CHECK_FALSE(c.tables[0].rotation);
  CHECK_FALSE(c.tables[0].catalogue);
  CHECK(c.tables[1].output.empty());
  CHECK(c.tables[1].output_index == 1);
  CHECK(c.tables[1].device == "/dev/input/event7");
  CHECK(c.tables[1].rotation == 90);
  REQUIRE(c.tables[1].catalogue);
  CHECK(c.tables[1].catalogue->title == "Right");
  REQUIRE(c.tables[1].catalogue->categories.size() == 1);

  // Each table's configuration: its own settings over the file's.
  const Config t0 = table_config(c, 0), t1 = table_config(c, 1);
  CHECK(t0.display.rotation == 180);
  CHECK(t0.catalogue == c.catalogue);
  CHECK(t1.display.rotation == 90);
  CHECK(t1.touch.calibration == std::array<double, 6>{-1, 0, 1, 0, 1, 0});
  CHECK(t1.catalogue.categories[0].label == "Blues");
  CHECK(table_count(c) == 2);
  CHECK(table_count(default_config()) == 1);
}

TEST_CASE("a touchscreen maps to the first table whose criteria all hold, and to none when no table names it") {
  const TouchscreenRoute route(parsed(two_tables));
  CHECK(route.table_for({"ILITEK Multi-Touch", "/dev/input/event3", "pci-0000:00:14.0-usb-0:3:1.0"}) == 0);
  // The name alone is not enough where the port is named too.
  CHECK(route.table_for({"ILITEK Multi-Touch", "/dev/input/event4", "pci-0000:00:14.0-usb-0:4:1.0"}) == -1);
  CHECK(route.table_for({"eGalax", "/dev/input/event7", ""}) == 1);
  CHECK(route.table_for({"eGalax", "/dev/input/event8", ""}) == -1);
}

TEST_CASE("with a single table every touchscreen is its own") {
  CHECK(TouchscreenRoute(default_config()).table_for({"anything", "/dev/input/event9", ""}) == 0);
  const TouchscreenRoute one(parsed("[[table]]\ntouchscreen.name_match = \"ILITEK\"\n"));
  CHECK(one.table_for({"eGalax", "/dev/input/event2", ""}) == 0);
}

TEST_CASE("a configuration without [[table]] sections has no tables listed and keeps its defaults") {
  CHECK(parsed("").tables.empty());
  CHECK(parsed("") == default_config());
}

TEST_CASE("a [[table]] device given by a link (/dev/input/by-path/...) matches the node it points to") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("fandeck-route-" + std::to_string(::getpid()));
  fs::create_directories(dir / "by-path");
  std::ofstream(dir / "event5") << "";
  fs::create_symlink("../event5", dir / "by-path" / "usb-panel-event");
  const TouchscreenRoute route(parsed("[[table]]\noutput = 0\ntouchscreen.name_match = \"A\"\n[[table]]\noutput = 1\n"
                                      "touchscreen.device = \"" + (dir / "by-path" / "usb-panel-event").string() + "\"\n"));
  CHECK(route.table_for({"B", (dir / "event5").string(), ""}) == 1);
  CHECK(route.table_for({"B", (dir / "event6").string(), ""}) == -1);
  fs::remove_all(dir);
}
