// EvdevSource and LibinputSource on mocked touchscreens against the file
// reader, for every trace: the same frames, and the same gestures.
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <iostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/mt_decoder.h"
#include "daemon/replay_clock.h"
#include "tests/umock/live_frames.h"

using namespace fandeck;
using namespace fandeck::umock;

#define SKIP_UNLESS(why)                           \
  if (const std::string w = (why); !w.empty()) {   \
    std::cout << "SKIP: " << w << '\n';            \
    return;                                        \
  }

namespace {

// The frames a libevdev source reads from a mocked device playing `rec`,
// with times made relative to the recording again.
std::vector<TouchFrame> through_evdev(const Recording& rec) {
  MockTouchscreen mock(rec.device, 1);
  mock.plug();
  EvdevSource src(mock.node());
  std::vector<TouchFrame> live;
  REQUIRE(mock.play(rec.events, [&] { pump(src, live, 0); }));
  pump(src, live, 0);
  for (TouchFrame& f : live) f.t_us -= mock.base_us();
  return live;
}

// The same through libinput's seat, the device hot-plugged and unplugged.
std::vector<TouchFrame> through_libinput(LibinputSource& src, const Recording& rec) {
  MockTouchscreen mock(rec.device, 2);
  mock.plug();
  std::vector<TouchFrame> live, after;
  REQUIRE(pump_until(src, after, [&] { return src.connected(); }));
  REQUIRE(mock.play(rec.events, [&] { pump(src, live, 0); }));
  pump(src, live, 0);
  mock.unplug();
  REQUIRE(pump_until(src, after, [&] { return !src.connected(); }));
  for (TouchFrame& f : live) f.t_us -= mock.base_us();
  return live;
}

// libinput refuses a device with min == max, and tracks at most 10
// protocol A contacts.
bool libinput_takes(const Trace& t) {
  return t.path.find("extreme-axes") == std::string::npos && t.path.find("20-contacts") == std::string::npos;
}

std::vector<std::pair<GestureType, std::int64_t>> kinds(const std::vector<TouchFrame>& frames) {
  Recognizer r;
  std::vector<std::pair<GestureType, std::int64_t>> out;
  for (const Gesture& g : recognise_all(r, frames)) out.emplace_back(g.type, g.t_us);
  return out;
}

}  // namespace

TEST_CASE("the libevdev source gives the file reader's frames for every trace") {
  SKIP_UNLESS(unavailable());
  for (const Trace& t : traces()) {
    INFO(t.path);
    Recording rec = read(t);
    std::vector<TouchFrame> live = through_evdev(rec), file = decode_all(rec.device, rec.events);
    CHECK(differ(touches(live), touches(file), 0) == "");
    REQUIRE(live.size() == file.size());
    for (std::size_t i = 0; i < live.size(); ++i) CHECK(live[i].t_us == file[i].t_us);
  }
}

TEST_CASE("the libinput source gives the file reader's frames for every trace with the device hot-plugged each time") {
  SKIP_UNLESS(unavailable());
  LibinputSource src("seat0");
  for (const Trace& t : traces()) {
    if (!libinput_takes(t)) continue;
    INFO(t.path);
    Recording rec = read(t);
    std::vector<TouchFrame> live = through_libinput(src, rec), file = decode_all(rec.device, rec.events);
    std::vector<Touch> want = as_libinput_sees(touches(file));
    if (rec.device.is_protocol_a()) {
      const AbsAxis& x = *rec.device.axis(ABS_MT_POSITION_X);
      CHECK(differ(landings_and_lifts(touches(live)), landings_and_lifts(want), (x.maximum - x.minimum) / 250) == "");
    } else {
      CHECK(differ(touches(live), want, 1) == "");
    }
  }
}

TEST_CASE("both live sources give the gestures fandeck gestures gives for every real trace") {
  SKIP_UNLESS(unavailable());
  LibinputSource li("seat0");
  for (const Trace& t : traces()) {
    if (t.path.find("/synthetic/") != std::string::npos) continue;
    INFO(t.path);
    Recording rec = read(t);
    const auto want = kinds(decode_all(rec.device, rec.events));
    CHECK(kinds(through_evdev(rec)) == want);
    CHECK(kinds(through_libinput(li, rec)) == want);
  }
}

