// Work and memory linear in the input: each file is generated here, and
// each case counts what the reader or decoder did (never the wall clock).
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <set>

#include "hostile_files.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::TempFile;

namespace {

DeviceInfo slotted_device(int slots) {
  DeviceInfo d;
  d.abs[ABS_MT_SLOT] = AbsAxis{0, 0, slots - 1, 0, 0, 0};
  d.abs[ABS_MT_TRACKING_ID] = AbsAxis{0, 0, 65535, 0, 0, 0};
  d.abs[ABS_MT_POSITION_X] = AbsAxis{0, 0, 1000, 0, 0, 0};
  d.abs[ABS_MT_POSITION_Y] = AbsAxis{0, 0, 1000, 0, 0, 0};
  for (auto& [code, a] : d.abs) d.codes[EV_ABS].insert(code);
  return d;
}

}  // namespace

TEST_CASE("one frame changing a slot's tracking id 100 000 times costs a probe or two per contact") {
  constexpr int n = 100000;
  MtDecoder dec(slotted_device(10));
  dec.feed({0, EV_ABS, ABS_MT_SLOT, 0});
  for (int i = 0; i < n; ++i) {
    dec.feed({0, EV_ABS, ABS_MT_TRACKING_ID, i % 2});  // two ids, alternating: every other one is taken
    dec.feed({0, EV_ABS, ABS_MT_POSITION_X, i % 1000});
    dec.feed({0, EV_ABS, ABS_MT_POSITION_Y, 7});
  }
  auto f = dec.feed({0, EV_SYN, SYN_REPORT, 0});
  REQUIRE(f);
  REQUIRE(f->contacts.size() == n);  // n - 1 ended in this frame, the last one down
  std::set<std::int32_t> ids;
  for (const Contact& c : f->contacts) ids.insert(c.id);
  CHECK(ids.size() == n);  // unique within the frame
  CHECK(f->contacts.back().state == ContactState::down);
  CHECK(f->contacts.front().state == ContactState::up);
  CHECK(dec.id_probes() <= 2u * n + 2);
  // The next frame: the ids of the ended contacts are free again.
  dec.feed({1, EV_ABS, ABS_MT_TRACKING_ID, -1});
  auto g = dec.feed({1, EV_SYN, SYN_REPORT, 0});
  REQUIRE(g);
  REQUIRE(g->contacts.size() == 1);
  CHECK(g->contacts[0].state == ContactState::up);
}

namespace {

const char* yaml_head =
    "# libinput record\nversion: 1\nndevices: 1\ndevices:\n- node: /dev/input/event0\n"
    "  evdev:\n    name: \"generated\"\n    id: [3, 1, 2, 1]\n"
    "    codes: {0: [0], 1: [330], 3: [47, 53, 54, 57]}\n"
    "    absinfo: {47: [0, 9, 0, 0, 0], 53: [0, 1000, 0, 0, 10], 54: [0, 1000, 0, 0, 10], 57: [0, 65535, 0, 0, 0]}\n"
    "    properties: [1]\n  events:\n";

// `frames` frames of one finger moving, as `libinput record` writes them.
std::string yaml_frames(int frames, int first = 0) {
  std::string s;
  for (int i = first; i < first + frames; ++i) {
    const std::string t = std::to_string(i / 100) + ", " + std::to_string((i % 100) * 10000);
    s += "  - evdev:\n";
    if (i == 0) s += "    - [" + t + ", 3, 57, 1]\n";
    s += "    - [" + t + ", 3, 53, " + std::to_string(i % 1000) + "]\n";
    s += "    - [" + t + ", 0, 0, 0]\n";
  }
  return s;
}

}  // namespace

TEST_CASE("an evemu file of P: lines is refused after the longest property bitmask") {
  std::string text = "N: props\n";
  for (int i = 0; i < 100000; ++i) text += "P: ff ff ff ff ff ff ff ff\n";
  TempFile f(".evemu", text);
  try {
    read_recording(f.path);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == f.path + ":10: P: property bitmask longer than any device has");
  }
  // The bits past INPUT_PROP_MAX of a legal one are dropped, not kept.
  TempFile ok(".evemu", "P: ff ff ff ff ff ff ff ff\nA: 35 0 9 0 0\nA: 36 0 9 0 0\nE: 0.0 0 0 0\n");
  Recording r = read_recording(ok.path);
  CHECK(r.device.properties.size() == INPUT_PROP_MAX + 1);
}

TEST_CASE("a large libinput recording is read in one pass, every event kept") {
  constexpr int frames = 200000;  // about 9 MiB
  TempFile f(".yaml", yaml_head + yaml_frames(frames));
  Recording r = read_recording(f.path);
  CHECK_FALSE(r.damage);
  CHECK(r.parse_passes == 1);
  REQUIRE(r.events.size() == 2u * frames + 1);
  CHECK(r.events.back().t_us == (frames - 1) * 10000LL);
  CHECK(r.device.name == "generated");
  CHECK(r.device.properties == std::set<int>{INPUT_PROP_DIRECT});
  // The events vector is the only thing that grows with the file.
  CHECK(r.events.capacity() * sizeof(RawEvent) <= 2 * f.text.size());
}

TEST_CASE("a quote left open near the end of a large recording: recovered in the same one pass") {
  constexpr int frames = 50000;
  std::string text = yaml_head + yaml_frames(frames) + "  - evdev:\n    - [\"9, 0, 0, 0, 0]\n" + yaml_frames(10, frames);
  TempFile f(".yaml", text);
  Recording r = read_recording(f.path);
  REQUIRE(r.damage);
  CHECK(r.parse_passes == 1);
  CHECK(r.events.size() == 2u * frames + 1);  // everything before the damage
  CHECK(decode_all(r.device, r.events).size() == frames);
}

TEST_CASE("a description with more YAML nodes than any device has is refused") {
  std::string codes;
  for (int i = 0; i < 70000; ++i) codes += "1, ";
  TempFile f(".yaml", "version: 1\ndevices:\n- evdev:\n    codes: {1: [" + codes + "1]}\n");
  try {
    read_recording(f.path);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == f.path + ":4: device description too large");
  }
}

TEST_CASE("evemu damage is found in the one pass that reads the events") {
  std::string text = "A: 35 0 1000 0 0\nA: 36 0 1000 0 0\nA: 2f 0 9 0 0\nA: 39 0 65535 0 0\n";
  for (int i = 0; i < 50000; ++i) text += "E: 0." + std::to_string(100000 + i) + " 3 35 " + std::to_string(i % 900) + "\nE: 0." + std::to_string(100000 + i) + " 0 0 0\n";
  text += "E: 1.0 3 zz 0\n";
  TempFile f(".evemu", text);
  Recording r = read_recording(f.path);
  REQUIRE(r.damage);
  CHECK(*r.damage == f.path + ":100005: bad event code 'zz'");
  CHECK(r.parse_passes == 1);
  CHECK(r.events.size() == 100000u);
}
