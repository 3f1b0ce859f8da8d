// The attract loop and blanking, on a table whose clock the test drives.
#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include "daemon/attract.h"
#include "daemon/config.h"
#include "daemon/mt_decoder.h"
#include "daemon/recording.h"
#include "daemon/settings.h"
#include "daemon/table.h"

using namespace fandeck;

namespace {

const std::string tour = std::string(FANDECK_SOURCE_DIR) + "/daemon/data/tour.yml";

std::vector<TouchFrame> tour_frames() {
  Recording rec = read_recording(tour);
  return decode_all(rec.device, rec.events);
}

struct Kiosk {
  Table table{table_options(default_config(), 1920, 1080)};
  Attract attract;
  std::int64_t now = 0;
  explicit Kiosk(AttractSettings s) : attract(s, tour_frames(), 0) { at(0); }

  // The clock moves to `ms`, as the run loop moves it.
  FanSnapshot at(std::int64_t ms) {
    now = ms * 1000;
    attract.advance(now, table);
    table.advance_to(now);
    return table.snapshot();
  }
  // A person taps the middle of the cover at `ms`: down, up 60 ms later.
  void tap_cover(std::int64_t ms, std::int32_t id) {
    const FanSnapshot s = at(ms);
    const glm::vec2 p = (s.cover.pivot + s.cover.tip) * 0.5f;
    Contact c;
    c.id = id;
    c.nx = p.x / 1920;
    c.ny = p.y / 1080;
    c.x_mm = c.nx * 520;
    c.y_mm = c.ny * 290;
    for (ContactState st : {ContactState::down, ContactState::up}) {
      c.state = st;
      const TouchFrame kept = attract.touch(TouchFrame{now, {c}}, table);
      if (!kept.contacts.empty()) table.feed(kept);
      at(ms += 60);
    }
  }
};

}  // namespace

TEST_CASE("after attract_after_s without a touch the tour plays; the first touch stops it, the fan is home and the tap is not acted on") {
  Kiosk k({10, 0});
  const FanSnapshot home = k.at(9'000);
  CHECK(k.attract.mode() == Mode::live);
  CHECK(home.open > 0.9f);
  k.at(10'000);
  CHECK(k.attract.mode() == Mode::attract);
  // The tour's locked fan has been moved away from home by now (its scene 2
  // ends 17.2 s in: fandeck-make-tour prints the scenes, 800 ms ahead).
  CHECK(glm::length(k.at(10'000 + 17'500).cover.pivot - home.cover.pivot) > 100);
  k.tap_cover(27'600, 1);
  CHECK(k.attract.mode() == Mode::live);
  FanSnapshot s = k.at(29'000);
  CHECK(glm::length(s.cover.pivot - home.cover.pivot) < 1);
  CHECK(s.open > 0.9f);  // the tap that stopped the loop did not close the fan
  k.tap_cover(29'000, 2);
  CHECK(k.at(31'000).open < 0.1f);  // the next tap does
  CHECK(k.attract.mode() == Mode::live);
}

TEST_CASE("the attract loop starts over from home when it ends, and plays the same again") {
  Kiosk k({5, 0});
  const std::vector<TouchFrame> frames = tour_frames();
  const std::int64_t pass_ms = (frames.back().t_us - frames.front().t_us) / 1000 + 3'000;
  const glm::vec2 first = k.at(5'000 + 9'000).cover.pivot;
  for (std::int64_t t = 5'000 + 9'000; t < 5'000 + pass_ms + 9'000; t += 500) k.at(t);
  const glm::vec2 second = k.at(5'000 + pass_ms + 9'000).cover.pivot;
  CHECK(k.attract.mode() == Mode::attract);
  CHECK(glm::length(second - first) < 2);
  CHECK(k.attract.next_deadline().has_value());
}

TEST_CASE("after blank_after_s the table blanks; a touch wakes it and is not acted on") {
  Kiosk k({0, 30});
  k.at(29'000);
  CHECK(k.attract.mode() == Mode::live);
  REQUIRE(k.attract.next_deadline() == 30'000'000);
  k.at(30'000);
  CHECK(k.attract.mode() == Mode::blank);
  CHECK_FALSE(k.attract.next_deadline().has_value());  // nothing to do until a touch
  k.tap_cover(40'000, 7);
  CHECK(k.attract.mode() == Mode::live);
  CHECK(k.at(42'000).open > 0.9f);
  k.tap_cover(42'000, 8);
  CHECK(k.at(44'000).open < 0.1f);
}

TEST_CASE("attract then blank: the loop plays until the blanking time, a touch brings the fan home") {
  Kiosk k({10, 20});
  const FanSnapshot home = k.at(1'000);
  k.at(10'000);
  CHECK(k.attract.mode() == Mode::attract);
  k.at(19'999);
  CHECK(k.attract.mode() == Mode::attract);
  k.at(20'000);
  CHECK(k.attract.mode() == Mode::blank);
  k.tap_cover(25'000, 3);
  CHECK(k.attract.mode() == Mode::live);
  CHECK(glm::length(k.at(26'000).cover.pivot - home.cover.pivot) < 1);
  CHECK(k.attract.next_deadline() == (25'000 + 60 + 10'000) * 1000);  // the up counts as the last touch
}

TEST_CASE("[kiosk] settings are read and checked") {
  auto ok = parse_config("[kiosk]\nattract_after_s = 90\nblank_after_s = 600\nattract_recording = \"/srv/loop.yml\"\n", "k.toml");
  REQUIRE(ok);
  CHECK(ok.config->kiosk.attract_after_s == 90);
  CHECK(ok.config->kiosk.blank_after_s == 600);
  CHECK(ok.config->kiosk.attract_recording == "/srv/loop.yml");
  CHECK(parse_config("[kiosk]\nattract_after_s = -1\n", "k.toml").error == "k.toml:2: kiosk.attract_after_s: must be in [0, 604800], got -1");
  CHECK(parse_config("[kiosk]\nattract_recording = \"loop.yml\"\n", "k.toml").error ==
        "k.toml:2: kiosk.attract_recording: must be an absolute path");
  CHECK(parse_config("[kiosk]\nblank = 3\n", "k.toml").error == "k.toml:2: unknown key 'kiosk.blank'");
}
