// Small or legal files that once crashed a reader or the decoder: each
// file is written by the test, and each case names the bug it pins.
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

#include "daemon/config.h"
#include "daemon/protocol_a.h"
#include "daemon/toml_depth.h"
#include "hostile_files.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;
using fandeck::test::TempFile;

namespace {
std::string bin() { return FANDECK_BIN; }
}  // namespace

TEST_CASE("an EV_ABS code beyond ABS_MAX in an evemu file is damage, not a crash") {
  // 43 bytes: a protocol-A device and one event libmtdev would look up in
  // its 64-entry axis table.
  TempFile f(".evemu", "A: 35 0 9 0 0\nA: 36 0 9 0 0\nE: 0.0 3 2ff 1\n");
  CHECK(f.text.size() == 43);
  Recording r = read_recording(f.path);
  REQUIRE(r.damage);
  CHECK(*r.damage == f.path + ":3: event code 0x2ff out of range for event type 3");
  CHECK(r.events.empty());
  for (const char* cmd : {" frames ", " gestures ", " replay --headless --fast ", " convert --slots -o /dev/null "}) {
    auto out = run(bin() + cmd + f.path);
    INFO(cmd);
    CHECK(out.status == 2);
    CHECK_THAT(out.err, Catch::Contains(f.path + ":3: event code 0x2ff out of range"));
  }
}

TEST_CASE("an EV_ABS code beyond ABS_MAX in a libinput record file is damage, not a crash") {
  TempFile f(".yaml",
             "version: 1\n"
             "devices:\n"
             "- evdev:\n"
             "    codes: {3: [53, 54]}\n"
             "    absinfo: {53: [0, 9, 0, 0, 0], 54: [0, 9, 0, 0, 0]}\n"
             "  events:\n"
             "  - evdev:\n"
             "    - [0, 0, 3, 767, 1]\n");
  Recording r = read_recording(f.path);
  REQUIRE(r.damage);
  CHECK(*r.damage == f.path + ":8: event code 0x2ff out of range for event type 3");
  auto out = run(bin() + " frames " + f.path);
  CHECK(out.status == 2);
  CHECK_THAT(out.err, Catch::Contains(f.path + ":8: event code 0x2ff out of range"));
}

TEST_CASE("protocol A: events no device can send never reach libmtdev's tables") {
  DeviceInfo d;
  d.abs[ABS_MT_POSITION_X] = AbsAxis{0, 0, 9, 0, 0, 0};
  d.abs[ABS_MT_POSITION_Y] = AbsAxis{0, 0, 9, 0, 0, 0};
  REQUIRE(d.is_protocol_a());
  ProtocolA a(d);
  std::vector<RawEvent> out;
  for (int code : {ABS_MAX + 1, 0x2ff, KEY_MAX, 0xffff}) a.put({0, EV_ABS, static_cast<std::uint16_t>(code), 1}, out);
  a.put({0, EV_SYN, SYN_REPORT, 0}, out);
  for (const RawEvent& e : out) CHECK((e.type != EV_ABS || e.code <= ABS_MAX));
  MtDecoder dec(d);
  CHECK_FALSE(dec.feed({0, EV_ABS, 0x2ff, 1}));
  CHECK_FALSE(dec.feed({0, EV_SYN, SYN_REPORT, 0}));
}

TEST_CASE("every event code is checked against its type's range") {
  CHECK(max_event_code(EV_SYN) == SYN_MAX);
  CHECK(max_event_code(EV_KEY) == KEY_MAX);
  CHECK(max_event_code(EV_ABS) == ABS_MAX);
  CHECK(max_event_code(EV_MSC) == MSC_MAX);
  CHECK(max_event_code(EV_MAX) < 0);  // no such type
  TempFile f(".evemu", "A: 35 0 9 0 0\nA: 36 0 9 0 0\nE: 0.0 4 8 1\nE: 0.0 0 0 0\n");
  Recording r = read_recording(f.path);
  REQUIRE(r.damage);
  CHECK(*r.damage == f.path + ":3: event code 0x8 out of range for event type 4");
}

TEST_CASE("convert --slots: timestamps never go backwards within a frame") {
  // Events stamped apart within one protocol-A frame, as a slow bus reports them.
  std::string text = "A: 35 0 1000 0 0\nA: 36 0 1000 0 0\nB: 01 00 00 00 00 00 00 00 00\n"
                     "B: 01 00 00 00 00 00 00 00 00\nB: 01 00 04 00 00 00 00 00 00\n";
  for (int frame = 0; frame < 4; ++frame) {
    const std::string t = "0.0" + std::to_string(frame) + "0";
    text += "E: " + t + "001 3 35 " + std::to_string(100 + frame) + "\n";
    text += "E: " + t + "002 3 36 100\n";
    text += "E: " + t + "003 0 2 0\n";
    if (frame == 0) text += "E: " + t + "004 1 14a 1\n";
    if (frame == 3) text += "E: " + t + "004 1 14a 0\n";
    text += "E: " + t + "005 0 0 0\n";
  }
  TempFile f(".evemu", text);
  const std::string out_path = f.path + ".yaml";
  auto conv = run(bin() + " convert --slots -o " + out_path + " " + f.path);
  REQUIRE(conv.status == 0);
  Recording b = read_recording(out_path);
  std::remove(out_path.c_str());
  REQUIRE(b.events.size() > 8);
  for (std::size_t i = 1; i < b.events.size(); ++i) {
    INFO("event " << i);
    CHECK(b.events[i].t_us >= b.events[i - 1].t_us);
  }
  Recording direct = to_protocol_b(read_recording(f.path));
  for (std::size_t i = 1; i < direct.events.size(); ++i) CHECK(direct.events[i].t_us >= direct.events[i - 1].t_us);
}

TEST_CASE("a configuration of one long dotted key is refused, not a stack overflow") {
  std::string key = "a";
  for (int i = 0; i < 32000; ++i) key += ".a";  // 64 KiB
  const ConfigLoad deep = parse_config("[fan]\n" + key + " = 1\n", "deep.toml");
  CHECK_FALSE(deep);
  CHECK(deep.error == "deep.toml:2: nested deeper than 32 levels (tables, dotted keys, arrays)");
  // Depth is counted across headers, dotted keys and inline tables.
  std::string header = "[t";
  for (int i = 0; i < 20; ++i) header += ".t";
  std::string inner = "x = {";
  for (int i = 0; i < 12; ++i) inner += "y = {";
  CHECK(parse_config(header + "]\n" + inner + "z = 1" + std::string(13, '}') + "\n", "mixed.toml").error ==
        "mixed.toml:2: nested deeper than 32 levels (tables, dotted keys, arrays)");
  // Quoted dots are no depth, and a legal configuration still parses.
  CHECK(toml_too_deep_line("\"" + key + "\" = 1\n") == 0);
  CHECK(toml_too_deep_line("a = '''\n" + key + "\n'''\nb = \"" + key + "\"\n") == 0);
  CHECK(toml_too_deep_line("a.b.c = [[1, 2], [3]]\n[x.y]\nz = {w = 1}\n") == 0);
  const ConfigLoad ok = parse_config("[display]\nwidth = 800\n", "ok.toml");
  INFO(ok.error);
  CHECK(ok);
}

TEST_CASE("SIGHUP with a too-deep configuration keeps the running one") {
  TempFile good(".toml", "[display]\nwidth = 800\nheight = 600\n");
  ConfigLoad first = load_config(good.path);
  REQUIRE(first);
  LiveConfig live(good.path, *first.config);
  std::string key = "a";
  for (int i = 0; i < 32000; ++i) key += ".a";
  std::ofstream(good.path, std::ios::binary | std::ios::trunc) << key << " = 1\n";
  const LiveConfig::Outcome out = live.reload();
  CHECK_FALSE(out.applied);
  CHECK(out.error == good.path + ":1: nested deeper than 32 levels (tables, dotted keys, arrays)");
  CHECK(live.current().display.width == first.config->display.width);
}

namespace {
// A protocol-A evemu file: `frames` frames of `contacts` contacts in a row,
// each with its own tracking id where `ids` (the device then has the axis).
std::string protocol_a_crowd(int frames, int contacts, bool ids) {
  std::string text = "N: crowd\nI: 0003 0001 0002 0001\nA: 35 0 4000 0 0\nA: 36 0 1000 0 0\n";
  if (ids) text += "A: 39 0 65535 0 0\n";
  for (int f = 0; f < frames; ++f) {
    const std::string t = "E: 0." + std::to_string(100000 + f * 10000).substr(1) + " ";
    for (int k = 0; k < contacts; ++k) {
      if (ids) text += t + "0003 0039 " + std::to_string(f * 100 + k) + "\n";
      text += t + "0003 0035 " + std::to_string(10 + 100 * k + f) + "\n";
      text += t + "0003 0036 500\n" + t + "0000 0002 0\n";
    }
    text += t + "0000 0000 0\n";
  }
  return text;
}
}  // namespace

TEST_CASE("protocol A: a frame of 32 contacts is cut at 24, where libmtdev would loop for ever") {
  // libmtdev 1.1.6's foreach_bit never ends once bit 31 of its slot mask
  // is set (a shift by 32): the evemu fuzzer's slow input, 2.5 KB here.
  TempFile f(".evemu", protocol_a_crowd(2, 32, false));
  Recording r = read_recording(f.path);
  REQUIRE_FALSE(r.damage);
  MtDecoder d(r.device);
  std::vector<TouchFrame> frames;
  for (const RawEvent& e : r.events)
    if (auto fr = d.feed(e)) frames.push_back(*fr);
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].contacts.size() == ProtocolA::max_contacts);
  CHECK(frames[1].contacts.size() == ProtocolA::max_contacts);
  for (std::size_t k = 0; k < frames[1].contacts.size(); ++k)
    CHECK(frames[1].contacts[k].x == static_cast<int>(11 + 100 * k));  // the first 24, tracked
  Recording b = to_protocol_b(r);
  for (const RawEvent& e : b.events)
    if (e.type == EV_ABS && e.code == ABS_MT_SLOT) CHECK(e.value < ProtocolA::slots);
}

TEST_CASE("protocol A with its own tracking ids: two crowds of new ids never overrun libmtdev's 32 slots") {
  // Last frame's ids all end as this frame's all begin: both hold slots.
  TempFile f(".evemu", protocol_a_crowd(3, 17, true));
  Recording r = read_recording(f.path);
  const auto frames = decode_all(r.device, r.events);
  REQUIRE(frames.size() == 3);
  for (const TouchFrame& fr : frames) {
    int down = 0;
    for (const Contact& c : fr.contacts) down += c.state != ContactState::up;
    CHECK(down == ProtocolA::max_contacts / 2);
  }
}

TEST_CASE("protocol A: a frame that never ends keeps a bounded part of itself") {
  DeviceInfo d;
  d.abs[ABS_MT_POSITION_X] = AbsAxis{0, 0, 999, 0, 0, 0};
  d.abs[ABS_MT_POSITION_Y] = AbsAxis{0, 0, 999, 0, 0, 0};
  ProtocolA a(d);
  std::vector<RawEvent> out;
  for (int i = 0; i < 100000; ++i) a.put({0, EV_KEY, BTN_TOUCH, i & 1}, out);
  a.put({0, EV_SYN, SYN_REPORT, 0}, out);
  CHECK(a.dropped_events() == 100000 - ProtocolA::max_passed_events);
  CHECK(out.size() <= static_cast<std::size_t>(ProtocolA::max_frame_events + 1));
}
