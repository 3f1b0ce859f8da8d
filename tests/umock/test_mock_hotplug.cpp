// Touchscreens that come and go, and a kernel buffer that overflows, on
// mocked devices: what a kiosk's touchscreen does on a bad day.
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <iostream>

#include "daemon/evdev_source.h"
#include "daemon/libinput_seat.h"
#include "daemon/mt_decoder.h"
#include "daemon/table.h"
#include "tests/umock/live_frames.h"

using namespace fandeck;
using namespace fandeck::umock;

#define SKIP_UNLESS(why)                           \
  if (const std::string w = (why); !w.empty()) {   \
    std::cout << "SKIP: " << w << '\n';            \
    return;                                        \
  }

namespace {

const char* drag = "evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu";

Recording drag_recording() { return read_recording(std::string(FANDECK_TRACES) + "/" + drag); }

// The events up to and including the n-th SYN_REPORT, and the rest.
std::pair<std::vector<RawEvent>, std::vector<RawEvent>> split(const std::vector<RawEvent>& events, int n) {
  std::size_t i = 0;
  for (int seen = 0; i < events.size() && seen < n; ++i)
    if (events[i].type == EV_SYN && events[i].code == SYN_REPORT) ++seen;
  return {{events.begin(), events.begin() + static_cast<long>(i)}, {events.begin() + static_cast<long>(i), events.end()}};
}

// A table whose calibration puts the recording's first touch on the fan's
// cover, so its drag grips the fan.
TableOptions on_the_cover(const Recording& rec) {
  TableOptions o;
  const FanSnapshot fan = Table(o).snapshot();
  const glm::vec2 mid = (fan.cover.pivot + fan.cover.tip) * 0.5f;
  const TouchFrame first = decode_all(rec.device, rec.events).front();
  o.calibration = {1, 0, mid.x / o.width - first.contacts[0].nx, 0, 1, mid.y / o.height - first.contacts[0].ny};
  return o;
}

void feed(Table& table, const std::vector<TouchFrame>& frames) {
  for (const TouchFrame& f : frames) table.feed(f);
}

// The last frame lifts every contact, cancelled.
bool ends_cancelled(const std::vector<TouchFrame>& frames) {
  if (frames.empty()) return false;
  for (const Contact& c : frames.back().contacts)
    if (c.state != ContactState::up || !c.cancelled) return false;
  return !frames.back().contacts.empty();
}

}  // namespace

TEST_CASE("libinput picks up a touchscreen plugged in while running and cancels its touch when it is unplugged mid-drag so the fan lets go and it works again when plugged back") {
  SKIP_UNLESS(unavailable());
  Recording rec = drag_recording();
  auto [first, rest] = split(rec.events, 60);
  LibinputSource src("seat0");
  std::vector<TouchFrame> frames;
  pump(src, frames, 0);
  CHECK_FALSE(src.connected());
  MockTouchscreen mock(rec.device, 3);
  mock.plug();
  REQUIRE(pump_until(src, frames, [&] { return src.connected(); }));
  REQUIRE(mock.play(first, [&] { pump(src, frames, 0); }));
  Table table(on_the_cover(rec));
  feed(table, frames);
  REQUIRE_FALSE(table.fan().at_rest());  // the finger holds the fan
  const std::size_t before = frames.size();
  mock.unplug();
  REQUIRE(pump_until(src, frames, [&] { return !src.connected(); }));
  REQUIRE(frames.size() == before + 1);
  CHECK(ends_cancelled(frames));
  feed(table, {frames.back()});
  table.advance_to(frames.back().t_us + 10'000'000);
  CHECK(table.fan().at_rest());

  // Plugged again: the same device, a new node behind it, and touches flow.
  mock.plug();
  REQUIRE(pump_until(src, frames, [&] { return src.connected(); }));
  std::vector<TouchFrame> again;
  REQUIRE(mock.play(rec.events, [&] { pump(src, again, 0); }));
  pump(src, again, 0);
  CHECK(differ(touches(again), touches(decode_all(rec.device, rec.events)), 1) == "");
}

TEST_CASE("libevdev cancels the touch of a touchscreen unplugged mid-drag so the fan lets go and the node plugged back opens and reads") {
  SKIP_UNLESS(unavailable());
  Recording rec = drag_recording();
  auto [first, rest] = split(rec.events, 60);
  MockTouchscreen mock(rec.device, 4);
  mock.plug();
  std::vector<TouchFrame> frames;
  {
    EvdevSource src(mock.node());
    REQUIRE(mock.play(first, [&] { pump(src, frames, 0); }));
    Table table(on_the_cover(rec));
    feed(table, frames);
    REQUIRE_FALSE(table.fan().at_rest());
    const std::size_t before = frames.size();
    mock.unplug();
    REQUIRE(pump_until(src, frames, [&] { return !src.connected(); }));
    REQUIRE(frames.size() == before + 1);
    CHECK(ends_cancelled(frames));
    feed(table, {frames.back()});
    table.advance_to(frames.back().t_us + 10'000'000);
    CHECK(table.fan().at_rest());
  }
  mock.plug();
  EvdevSource src(mock.node());
  std::vector<TouchFrame> again;
  REQUIRE(mock.play(rec.events, [&] { pump(src, again, 0); }));
  pump(src, again, 0);
  CHECK(differ(touches(again), touches(decode_all(rec.device, rec.events)), 0) == "");
}

TEST_CASE("libevdev resyncs to the device's true state after a SYN_DROPPED mid-touch and the touches carry on") {
  SKIP_UNLESS(unavailable());
  Recording rec = read_recording(std::string(FANDECK_TRACES) + "/evemu-devices_atmel-maxtouch_4finger-drag-down.evemu");
  auto [head, tail] = split(rec.events, 12);
  auto [lost, after] = split(tail, 6);
  MockTouchscreen mock(rec.device, 5);
  mock.plug();
  EvdevSource src(mock.node());
  std::vector<TouchFrame> frames;
  REQUIRE(mock.play(head, [&] { pump(src, frames, 0); }));
  const std::size_t resync = frames.size();
  REQUIRE(mock.drop(lost, [&] { pump(src, frames, 0); }));
  pump(src, frames, 0);
  REQUIRE(frames.size() == resync + 1);  // the true state, as one frame

  // The file reader, which saw every event, knows the true state.
  std::vector<RawEvent> seen = head;
  seen.insert(seen.end(), lost.begin(), lost.end());
  const std::vector<TouchFrame> truth = decode_all(rec.device, seen);
  auto positions = [](const TouchFrame& f) {
    std::vector<std::tuple<int, int, int, int>> out;
    for (const Contact& c : f.contacts)
      if (c.state != ContactState::up) out.emplace_back(c.id, c.slot, c.x, c.y);
    return out;
  };
  CHECK(positions(frames[resync]) == positions(truth.back()));
  for (const Contact& c : frames[resync].contacts) CHECK_FALSE(c.cancelled);

  // And from there on, what the file gives.
  REQUIRE(mock.play(after, [&] { pump(src, frames, 0); }));
  pump(src, frames, 0);
  const std::vector<TouchFrame> all = decode_all(rec.device, rec.events);
  std::vector<TouchFrame> live_rest(frames.begin() + static_cast<long>(resync) + 1, frames.end());
  std::vector<TouchFrame> file_rest(all.end() - static_cast<long>(live_rest.size()), all.end());
  CHECK(differ(touches(live_rest), touches(file_rest), 0) == "");
}

