#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "daemon/config.h"

using namespace fandeck;
namespace fs = std::filesystem;

namespace {

const std::string configs = FANDECK_SOURCE_DIR "/tests/kiosk/configs";

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "fandeck-config-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("the documented fandeck.toml loads and equals the built-in defaults") {
  const ConfigLoad loaded = load_config(FANDECK_SOURCE_DIR "/daemon/fandeck.toml");
  INFO(loaded.error);
  REQUIRE(loaded);
  const Config defaults = default_config();
  CHECK(loaded.config->catalogue == defaults.catalogue);
  CHECK(loaded.config->fan == defaults.fan);
  CHECK(loaded.config->gestures == defaults.gestures);
  CHECK(loaded.config->display == defaults.display);
  CHECK(loaded.config->touch == defaults.touch);
  CHECK(loaded.config->control == defaults.control);
  CHECK(*loaded.config == defaults);
}

TEST_CASE("the built-in catalogue is the demo deck of paint colours") {
  const Catalogue c = default_config().catalogue;
  CHECK(c == demo_catalogue());  // the fan's own demo deck: one owner
  CHECK(c.title == "Paint colours");
  REQUIRE(c.categories.size() == 12);
  CHECK(c.categories[0].label == "Reds");
  for (const auto& cat : c.categories) CHECK(cat.subs.size() == 8);
}

TEST_CASE("an empty file is the defaults") {
  const ConfigLoad loaded = parse_config("", "empty.toml");
  REQUIRE(loaded);
  CHECK(*loaded.config == default_config());
}

TEST_CASE("a partial file overrides only the keys it sets") {
  const ConfigLoad loaded = load_config(configs + "/good/partial.toml");
  INFO(loaded.error);
  REQUIRE(loaded);
  const Config& c = *loaded.config;
  const Config d = default_config();
  CHECK(c.catalogue.title == "Tiles");
  REQUIRE(c.catalogue.categories.size() == 2);  // replaces the demo deck
  CHECK(c.catalogue.categories[0].rgb == std::array<std::uint8_t, 3>{0xa0, 0x52, 0x2d});
  REQUIRE(c.catalogue.categories[0].subs.size() == 1);
  CHECK(c.catalogue.categories[0].subs[0].label == "Glazed \"blue\"");
  CHECK(c.catalogue.categories[1].subs.empty());
  CHECK(c.fan.lock_stiffness == 1.0);
  CHECK(c.fan.grid_arrival_ms == 250);
  CHECK(c.fan.reorient_stiffness == d.fan.reorient_stiffness);
  CHECK(c.fan.blade_length_px == d.fan.blade_length_px);
  CHECK(c.gestures.long_press_ms == 650);
  CHECK(c.gestures.touch_slop_mm == d.gestures.touch_slop_mm);
  CHECK_FALSE(c.display.fullscreen);
  CHECK(c.display.driver == "offscreen");
  CHECK(c.display.width == d.display.width);
  CHECK(c.touch.backend == TouchBackend::libevdev);
  CHECK(c.touch.device == "/dev/input/by-path/platform-touch-event");
  CHECK(c.touch.calibration == std::array<double, 6>{0, -1, 1, 1, 0, 0});
  CHECK(c.touch.seat == "seat0");
  CHECK(c.control.socket == "/tmp/fandeck-test/control");
}

// Each file in configs/bad starts with "# expect: LINE: reason".
TEST_CASE("every bad file is reported as path:line: reason") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(configs + "/bad")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 15);
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    REQUIRE(first.rfind("# expect: ", 0) == 0);
    const std::string expected = f.string() + ":" + first.substr(10);
    const ConfigLoad loaded = load_config(f.string());
    INFO(f.filename().string());
    CHECK_FALSE(loaded);
    CHECK(loaded.error == expected);
  }
}

TEST_CASE("an unreadable or missing file is an error without a line") {
  const ConfigLoad loaded = load_config("/nonexistent/fandeck.toml");
  CHECK_FALSE(loaded);
  CHECK(loaded.error == "/nonexistent/fandeck.toml: cannot open: No such file or directory");
}

TEST_CASE("garbage bytes are a parse error, not a crash") {
  std::string junk;
  for (int i = 0; i < 512; ++i) junk += static_cast<char>((i * 151 + 7) % 256);
  const ConfigLoad loaded = parse_config(junk, "junk.toml");
  CHECK_FALSE(loaded);
  CHECK(loaded.error.rfind("junk.toml:", 0) == 0);
}

TEST_CASE("reload keeps the running configuration when the new file is bad") {
  TempDir dir;
  const fs::path file = dir.path / "fandeck.toml";
  write_file(file, "[fan]\nlock_stiffness = 0.25\n");
  ConfigLoad first = load_config(file.string());
  REQUIRE(first);
  LiveConfig live(file.string(), *first.config);
  CHECK(live.current().fan.lock_stiffness == 0.25);

  write_file(file, "[fan]\nlock_stiffness = 0.9\nlock_stifness = 0.1\n");
  LiveConfig::Outcome bad = live.reload();
  CHECK_FALSE(bad.applied);
  CHECK(bad.error == file.string() + ":3: unknown key 'fan.lock_stifness'");
  CHECK(live.current().fan.lock_stiffness == 0.25);

  fs::remove(file);
  CHECK_FALSE(live.reload().applied);
  CHECK(live.current().fan.lock_stiffness == 0.25);

  write_file(file, "[fan]\nlock_stiffness = 0.9\n");
  LiveConfig::Outcome good = live.reload();
  CHECK(good.applied);
  CHECK(good.error.empty());
  CHECK(live.current().fan.lock_stiffness == 0.9);
}

TEST_CASE("fandeck config check prints ok or the located error") {
  std::ostringstream out, err;
  CHECK(config_check_command(FANDECK_SOURCE_DIR "/daemon/fandeck.toml", out, err) == 0);
  CHECK(out.str() == FANDECK_SOURCE_DIR "/daemon/fandeck.toml: ok\n");
  CHECK(err.str().empty());

  std::ostringstream out2, err2;
  const std::string bad = configs + "/bad/typo-key.toml";
  CHECK(config_check_command(bad, out2, err2) == 1);
  CHECK(out2.str().empty());
  CHECK(err2.str() == bad + ":4: unknown key 'fan.lock_stifness'\n");
}

TEST_CASE("the default config path follows the install prefix") {
  const std::string path = default_config_path();
  CHECK(path.size() > std::string("/fandeck/fandeck.toml").size());
  CHECK(path.substr(path.size() - 21) == "/fandeck/fandeck.toml");
}

TEST_CASE("a command reads the file it names, else the installed one, else the built-in defaults") {
  TempDir dir;
  const fs::path good = dir.path / "good.toml", bad = dir.path / "bad.toml";
  write_file(good, "[catalogue]\ntitle = \"Inks\"\n");
  write_file(bad, "[fan]\nno_such_key = 1\n");
  std::ostringstream err;
  const std::optional<Config> named = load_config_or_default(good.string(), err);
  REQUIRE(named);
  CHECK(named->catalogue.title == "Inks");
  CHECK(err.str().empty());

  CHECK_FALSE(load_config_or_default(bad.string(), err));
  CHECK(err.str().rfind(bad.string() + ":2:", 0) == 0);

  CHECK(config_path_or_default(good.string()) == good.string());
  if (fs::exists(default_config_path())) {
    CHECK(config_path_or_default("") == default_config_path());
  } else {  // nothing installed here: the defaults, no error
    std::ostringstream quiet;
    const std::optional<Config> none = load_config_or_default("", quiet);
    REQUIRE(none);
    CHECK(*none == default_config());
    CHECK(quiet.str().empty());
    CHECK(config_path_or_default("").empty());
  }
}
