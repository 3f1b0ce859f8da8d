// EvdevSource and LibinputSource on mocked touchscreens against the file
// reader, for every trace.
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <iostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/mt_decoder.h"
#include "tests/umock/live_frames.h"

using namespace fandeck;
using namespace fandeck::umock;

#define SKIP_UNLESS(why)                           \
  if (const std::string w = (why); !w.empty()) {   \
    std::cout << "SKIP: " << w << '\n';            \
    return;                                        \
  }

TEST_CASE("the libevdev source gives the file reader's frames for every trace") {
  SKIP_UNLESS(unavailable());
  for (const Trace& t : traces()) {
    INFO(t.path);
    Recording rec = read(t);
    MockTouchscreen mock(rec.device, 1);
    mock.plug();
    EvdevSource src(mock.node());
    std::vector<TouchFrame> live;
    REQUIRE(mock.play(rec.events, [&] { pump(src, live, 0); }));
    pump(src, live, 0);
    std::vector<TouchFrame> file = decode_all(rec.device, rec.events);
    CHECK(differ(touches(live), touches(file), 0) == "");
    REQUIRE(live.size() == file.size());
    for (std::size_t i = 0; i < live.size(); ++i) CHECK(live[i].t_us - mock.base_us() == file[i].t_us);
  }
}

TEST_CASE("the libinput source gives the file reader's frames for every trace, hot-plugged one after another") {
  SKIP_UNLESS(unavailable());
  LibinputSource src("seat0");
  std::vector<TouchFrame> ignored;
  for (const Trace& t : traces()) {
    // libinput refuses a device with min == max, and tracks at most 10
    // protocol A contacts.
    if (t.path.find("extreme-axes") != std::string::npos || t.path.find("20-contacts") != std::string::npos) continue;
    INFO(t.path);
    Recording rec = read(t);
    MockTouchscreen mock(rec.device, 2);
    mock.plug();
    REQUIRE(pump_until(src, ignored, [&] { return src.connected(); }));
    std::vector<TouchFrame> live;
    REQUIRE(mock.play(rec.events, [&] { pump(src, live, 0); }));
    pump(src, live, 0);
    std::vector<TouchFrame> file = decode_all(rec.device, rec.events);
    std::vector<Touch> want = as_libinput_sees(touches(file));
    if (rec.device.is_protocol_a()) {
      const AbsAxis& x = *rec.device.axis(ABS_MT_POSITION_X);
      CHECK(differ(landings_and_lifts(touches(live)), landings_and_lifts(want), (x.maximum - x.minimum) / 250) == "");
    } else {
      CHECK(differ(touches(live), want, 1) == "");
    }
    mock.unplug();
    REQUIRE(pump_until(src, ignored, [&] { return !src.connected(); }));
  }
}
