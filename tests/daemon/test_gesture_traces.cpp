// The recogniser on every real trace, through the decoder, with the whole
// surface as one part binding everything (as `fandeck gestures` runs it).
// Each expected sequence was read off the recording by hand (PROVENANCE.md
// says what was done on the panel); drag_move/hold2_move are counted, not listed.
#include <catch2/catch.hpp>

#include "daemon/gesture_json.h"
#include "daemon/replay_clock.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::run;
using fandeck::test::trace;

namespace {

std::string sequence(const std::vector<Gesture>& gs) {
  std::string s;
  for (const Gesture& g : gs) {
    if (g.type == GestureType::drag_move || g.type == GestureType::hold2_move) continue;
    s += std::string(to_string(g.type)) + "[";
    for (std::size_t i = 0; i < g.contacts.size(); ++i) s += (i ? "," : "") + std::to_string(g.contacts[i]);
    s += "] ";
  }
  return s;
}

std::vector<Gesture> gestures_of(const std::string& file, const std::string& desc = {}) {
  Recording rec = read_recording(trace(file), desc.empty() ? desc : trace(desc));
  Recognizer r;
  return recognise_all(r, decode_all(rec.device, rec.events));
}

}  // namespace

TEST_CASE("gestures of the real traces") {
  // One finger up and down the screen: a single drag.
  CHECK(sequence(gestures_of("evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu")) ==
        "drag_begin[6] drag_end[6] ");
  CHECK(sequence(gestures_of("evemu-devices_ep0430m09_1finger-drag-up-down.evemu")) == "drag_begin[0] drag_end[0] ");
  // Nine quick taps ~230 ms apart within a few mm: where a part binds double
  // tap, each pair inside the window is a double tap; the ninth stays a tap.
  CHECK(sequence(gestures_of("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu")) ==
        "double_tap[3,4] double_tap[5,6] double_tap[7,8] double_tap[9,10] tap[11] ");
  // Two fingers resting: the two-finger hold (the lock).
  CHECK(sequence(gestures_of("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu")) ==
        "hold2_begin[7,8] hold2_end[7,8] ");
  // Four fingers landing within 111 ms and dragging: the first pair holds
  // and moves; the others ride along in its group.
  CHECK(sequence(gestures_of("evemu-devices_atmel-maxtouch_4finger-drag-down.evemu")) ==
        "hold2_begin[21,22] hold2_end[21,22] ");
  // Two fingers swiping together: a moving pair.
  CHECK(sequence(gestures_of("evemu-devices_ep0430m09_2finger-scroll-down.evemu")) ==
        "hold2_begin[13,14] hold2_end[13,14] ");
  // Dell Canvas: two-finger hold; four-finger drag whose first finger moved
  // before the others landed (a drag); five fingers; one fast swipe that
  // slows before lifting (a drag, not a flick).
  CHECK(sequence(gestures_of("evemu-devices_dell-canvas-touch_multi.evemu")) ==
        "hold2_begin[0,1] hold2_end[0,1] drag_begin[2] drag_end[2] hold2_begin[6,7] hold2_end[6,7] "
        "drag_begin[11] drag_end[11] ");
  // Protocol A: the first finger rests alone for 1.27 s before the second
  // lands, so it is a long press; the late second finger changes nothing.
  CHECK(sequence(gestures_of("evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events",
                             "evemu-devices_ntrig-multitouch.desc")) == "long_press[0] ");
}

TEST_CASE("fandeck gestures prints one JSON line per gesture in screen pixels") {
  auto r = run(std::string(FANDECK_BIN) + " gestures --size 800x480 " +
               trace("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu"));
  REQUIRE(r.status == 0);
  // The first double tap is where the first tap landed: device (340, 242) of
  // 799 x 479 on an 800 x 480 screen.
  CHECK(r.out.rfind(R"({"t_ms":316.6,"type":"double_tap","contacts":[3,4],"x":340.4,"y":242.5})", 0) == 0);
  auto drag = run(std::string(FANDECK_BIN) + " gestures " + trace("evemu-devices_ep0430m09_1finger-drag-up-down.evemu"));
  REQUIRE(drag.status == 0);
  CHECK_THAT(drag.out, Catch::Contains(R"("type":"drag_move")") && Catch::Contains(R"("vx":)"));
  auto bad = run(std::string(FANDECK_BIN) + " gestures --size 0x10 " + trace("synthetic/palm.evemu"));
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::StartsWith("--size: "));
}
