// The recording readers: device descriptions, every format variant, and
// bad input reported as "path:line: reason" (exit code 2 from the CLI).
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "daemon/recording.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;
using fandeck::test::trace;

namespace {
std::string bin() { return FANDECK_BIN; }
std::string error_of(const std::string& path, const std::string& desc = {}) {
  try {
    read_recording(path, desc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("evemu 1.3: the device description") {
  Recording r = read_recording(trace("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu"));
  CHECK(r.format == RecordingFormat::evemu);
  CHECK(r.device.name == "Atmel maXTouch Touchscreen");
  CHECK(r.device.bustype == 0x18);
  CHECK(r.device.slot_count() == 10);
  CHECK(r.device.properties == std::set<int>{INPUT_PROP_DIRECT});
  CHECK(r.device.has(EV_KEY, BTN_TOUCH));
  REQUIRE(r.device.axis(ABS_MT_POSITION_X));
  CHECK(r.device.axis(ABS_MT_POSITION_X)->maximum == 799);
  CHECK(r.device.axis(ABS_MT_POSITION_Y)->maximum == 479);
  CHECK(r.device.axis(ABS_MT_POSITION_X)->resolution == 0);
  CHECK(r.device.axis(ABS_MT_TOOL_TYPE)->maximum == 2);
  CHECK(r.events.size() == 84);
  CHECK(r.events.front().t_us == 0);
  CHECK_FALSE(r.damage);
}

TEST_CASE("evemu: a UTF-8 name, non-square resolution, absolute timestamps") {
  Recording r = read_recording(trace("evemu-devices_dell-canvas-touch_multi.evemu"));
  CHECK(r.device.name == "Advanced Silicon S.A. CoolTouch\u00ae System");
  CHECK(r.device.vendor == 0x2575);
  CHECK(r.device.axis(ABS_MT_POSITION_X)->resolution == 55);
  CHECK(r.device.axis(ABS_MT_POSITION_Y)->resolution == 98);
  CHECK(r.device.slot_count() == 5);
  Recording s = read_recording(trace("synthetic/single-touch.evemu"));  // starts at t = 1000 s
  CHECK(s.events.front().t_us == 0);
  CHECK(s.events.back().t_us == 520000);
}

TEST_CASE("evemu 1.0 split format: .desc holds the device, .events the events") {
  Recording r = read_recording(trace("evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events"),
                               trace("evemu-devices_ntrig-multitouch.desc"));
  CHECK(r.device.name == "N-Trig MultiTouch");
  CHECK(r.device.vendor == 0x1b96);
  CHECK(r.device.is_protocol_a());
  CHECK(r.device.properties.empty());  // no INPUT_PROP_DIRECT on this real touchscreen
  CHECK(r.device.axis(ABS_MT_POSITION_X)->maximum == 9600);
  CHECK(r.device.axis(ABS_MT_POSITION_X)->resolution == 0);  // four-number A: lines
  CHECK(r.device.has(EV_KEY, BTN_TOUCH));
  CHECK(r.events.size() > 1000);
  // The events file alone has no device.
  CHECK_THAT(error_of(trace("evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events")),
             Catch::Contains("no device description"));
}

TEST_CASE("libinput record YAML: the touch device of several, comments and libinput blocks") {
  Recording r = read_recording(trace("synthetic/two-devices.yaml"));
  CHECK(r.format == RecordingFormat::libinput_record);
  CHECK(r.device.name == "Synthetic \"Touch\" Panel");
  CHECK(r.device.vendor == 1267);
  CHECK(r.device.axis(ABS_MT_POSITION_X)->resolution == 5);
  CHECK(r.device.slot_count() == 10);
  REQUIRE(r.events.size() == 12);
  CHECK(r.events[0].t_us == 0);
  CHECK(r.events[6].t_us == 8000);
  CHECK(r.events[1].code == ABS_MT_TRACKING_ID);
  CHECK(r.events[1].value == 42);
}

TEST_CASE("convert: evemu to libinput record and back gives the same recording") {
  for (const char* name : {"evemu-devices_dell-canvas-touch_multi.evemu", "synthetic/palm.evemu"}) {
    Recording a = read_recording(trace(name));
    std::string path = std::string("/tmp/fandeck-convert-") + std::to_string(::getpid()) + ".yaml";
    {
      std::ofstream out(path);
      write_libinput_record(a, out);
    }
    Recording b = read_recording(path);
    std::remove(path.c_str());
    CHECK(b.device.name == a.device.name);
    CHECK(b.device.codes == a.device.codes);
    CHECK(b.device.properties == a.device.properties);
    REQUIRE(b.events.size() == a.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
      REQUIRE(b.events[i].t_us == a.events[i].t_us);
      REQUIRE(b.events[i].code == a.events[i].code);
      REQUIRE(b.events[i].value == a.events[i].value);
    }
    for (auto& [code, axis] : a.device.abs) {
      CHECK(b.device.abs.at(code).maximum == axis.maximum);
      CHECK(b.device.abs.at(code).resolution == axis.resolution);
    }
  }
}

TEST_CASE("malformed recordings: path:line: reason") {
  auto t = [](const char* n) { return trace(std::string("synthetic/") + n); };
  CHECK(error_of(t("bad-garbage.bin")) == t("bad-garbage.bin") + ":1: binary data, not an evemu recording");
  CHECK(error_of(t("bad-header.evemu")) == t("bad-header.evemu") + ":111: bad maximum 'seven'");
  CHECK(error_of(t("bad-version.yaml")) == t("bad-version.yaml") + ":5: unsupported libinput record version 7");
  CHECK(error_of(trace("does-not-exist.evemu")) == trace("does-not-exist.evemu") + ": cannot open file");
}

TEST_CASE("hostile descriptions are refused with path:line") {
  auto t = [](const char* n) { return trace(std::string("synthetic/") + n); };
  CHECK(error_of(t("bad-slot-range.evemu")) ==
        t("bad-slot-range.evemu") + ":14: absurd ABS_MT_SLOT range (slots must count from 0, at most 256)");
  CHECK(error_of(t("bad-bitmask.evemu")) == t("bad-bitmask.evemu") + ":16: B: bitmask longer than any event type has codes");
}

TEST_CASE("YAML aliases cannot blow a small file up into billions of events") {
  Recording r = read_recording(trace("synthetic/bad-alias.yaml"));
  REQUIRE(r.damage);
  CHECK_THAT(*r.damage, Catch::Contains("more events than the file can hold"));
  CHECK(r.events.size() < 20000);  // bounded by the file's size, not 150 000
}

TEST_CASE("a recording that ends inside a frame says so; a clock stepping back is survived") {
  Recording r = read_recording(trace("synthetic/ends-inside-frame.evemu"));
  REQUIRE(r.damage);
  CHECK(*r.damage == trace("synthetic/ends-inside-frame.evemu") + ":51: ends inside a frame (no SYN_REPORT after it)");
  Recording b = read_recording(trace("synthetic/clock-step-back.evemu"));
  CHECK_FALSE(b.damage);
  for (std::size_t i = 1; i < b.events.size(); ++i) REQUIRE(b.events[i].t_us >= b.events[i - 1].t_us);
  CHECK(decode_all(b.device, b.events).size() == 8);
}

TEST_CASE("YAML cut at a line end is recovered up to the damage") {
  Recording r = read_recording(trace("synthetic/truncated-line-end.yaml"));
  REQUIRE(r.damage);
  CHECK(r.events.size() == 9);
  CHECK(decode_all(r.device, r.events).size() == 2);  // the landing and the move
}

TEST_CASE("damaged recordings keep the events before the damage") {
  auto t = [](const char* n) { return trace(std::string("synthetic/") + n); };
  Recording a = read_recording(t("bad-truncated.evemu"));
  REQUIRE(a.damage);
  CHECK(*a.damage == t("bad-truncated.evemu") + ":139: E: needs time, type, code and value");
  CHECK(a.events.size() == 20);
  Recording b = read_recording(t("bad-absurd.evemu"));
  REQUIRE(b.damage);
  CHECK(*b.damage == t("bad-absurd.evemu") + ":129: bad event value '99999999999'");
  CHECK(b.events.size() == 10);
  Recording c = read_recording(t("bad-wrong-type.yaml"));
  REQUIRE(c.damage);
  CHECK(*c.damage == t("bad-wrong-type.yaml") + ":60: event value 'far' is not a valid number");
  CHECK(c.events.size() == 6);
  Recording d = read_recording(t("bad-truncated.yaml"));  // YAML cut off mid-list
  REQUIRE(d.damage);
  CHECK_THAT(*d.damage, Catch::StartsWith(t("bad-truncated.yaml") + ":61: "));
  CHECK(d.events.size() == 7);
  // What was decoded before the damage is all there: the first tap.
  auto frames = decode_all(a.device, a.events);
  REQUIRE(frames.size() >= 2);
  CHECK(frames[0].contacts[0].state == ContactState::down);
  CHECK(frames[1].contacts[0].state == ContactState::up);
}

TEST_CASE("arbitrary bytes never crash a reader") {
  std::uint32_t s = 99;
  auto next = [&] { return s = s * 1103515245u + 12345u; };
  const std::string base = trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  std::ifstream in(base);
  std::stringstream buf;
  buf << in.rdbuf();
  // The same trace in both formats, so both readers and the decoder behind
  // them see damaged versions of a real touch recording.
  std::ostringstream yaml;
  write_libinput_record(read_recording(base), yaml);
  const std::string good[] = {buf.str(), yaml.str()};
  const char* ext[] = {".evemu", ".yaml"};
  std::string path = "/tmp/fandeck-fuzz-" + std::to_string(::getpid());
  std::size_t decoded = 0;
  for (int round = 0; round < 300; ++round) {
    for (int k = 0; k < 2; ++k) {
      std::string text = good[k];
      for (int n = 0; n < 1 + round % 20; ++n) text[next() % text.size()] = static_cast<char>(next() & 0xff);
      if (round % 3 == 0) text.resize(next() % text.size());
      const std::string p = path + ext[k];
      {
        std::ofstream out(p, std::ios::binary);
        out << text;
      }
      try {
        Recording r = read_recording(p);
        DecoderOptions opt;
        opt.source = p;
        decoded += decode_all(r.device, r.events, opt).size();
      } catch (const InputError& e) {
        CHECK_THAT(std::string(e.what()), Catch::StartsWith(p));
      }
      std::remove(p.c_str());
    }
  }
  CHECK(decoded > 200);  // many damaged files still decode up to their damage
}

TEST_CASE("fandeck frames: JSON lines, exit 0; bad input exits 2 with path:line") {
  auto ok = run(bin() + " frames " + trace("synthetic/palm.evemu"));
  CHECK(ok.status == 0);
  CHECK(ok.out.rfind(R"({"t_us":0,"contacts":[{"id":10,"slot":0,"state":"down","palm":false,)", 0) == 0);
  CHECK(std::count(ok.out.begin(), ok.out.end(), '\n') == 3);

  auto bad = run(bin() + " frames " + trace("synthetic/bad-header.evemu"));
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err == trace("synthetic/bad-header.evemu") + ":111: bad maximum 'seven'\n");

  auto cut = run(bin() + " frames " + trace("synthetic/bad-truncated.evemu"));
  CHECK(cut.status == 2);
  CHECK(std::count(cut.out.begin(), cut.out.end(), '\n') == 4);  // two taps before the cut
  CHECK_THAT(cut.err, Catch::StartsWith(trace("synthetic/bad-truncated.evemu") + ":139: "));

  auto split = run(bin() + " frames " + trace("evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events") +
                   " --desc " + trace("evemu-devices_ntrig-multitouch.desc"));
  CHECK(split.status == 0);
  CHECK(std::count(split.out.begin(), split.out.end(), '\n') == 219);

  CHECK(run(bin() + " frames").status == 1);  // usage error
  auto help = run(bin() + " --help");
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("frames") && Catch::Contains("convert") && Catch::Contains("devices"));
  CHECK(run(bin() + " frames --help").status == 0);
}
