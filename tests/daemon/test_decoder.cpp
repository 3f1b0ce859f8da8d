// The MT decoder on synthetic recordings whose right answer is known
// exactly (tests/traces/synthetic/, each file says what it holds).
#include <linux/input.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "trace_util.h"

using namespace fandeck;
using fandeck::test::decode_file;
using fandeck::test::trace;

namespace {

struct Expect {
  std::int32_t id, slot;
  ContactState state;
  std::int32_t x, y;
  bool palm = false, cancelled = false;
};

void check_frame(const TouchFrame& f, std::int64_t t_us, std::vector<Expect> want) {
  INFO("frame at " << f.t_us << " us");
  CHECK(f.t_us == t_us);
  REQUIRE(f.contacts.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Contact& c = f.contacts[i];
    INFO("contact " << i);
    CHECK(c.id == want[i].id);
    CHECK(c.slot == want[i].slot);
    CHECK(c.state == want[i].state);
    CHECK(c.x == want[i].x);
    CHECK(c.y == want[i].y);
    CHECK(c.palm == want[i].palm);
    CHECK(c.cancelled == want[i].cancelled);
  }
}

constexpr auto down = ContactState::down;
constexpr auto move = ContactState::move;
constexpr auto up = ContactState::up;

}  // namespace

TEST_CASE("protocol B: a tracking id reused after release starts a new contact") {
  auto f = decode_file(trace("synthetic/tracking-reuse.evemu"));
  REQUIRE(f.size() == 8);
  check_frame(f[0], 0, {{5, 0, down, 100, 100}});
  check_frame(f[1], 10000, {{5, 0, move, 110, 100}});
  check_frame(f[2], 20000, {{5, 0, up, 110, 100}});
  check_frame(f[3], 100000, {{5, 0, down, 200, 200}});
  check_frame(f[4], 110000, {{5, 0, up, 200, 200}});
  check_frame(f[5], 200000, {{7, 0, down, 300, 200}});
  // Id 7 -> 8 in one frame, no -1 between: 7 ends where it was, 8 lands.
  check_frame(f[6], 210000, {{7, 0, up, 300, 200}, {8, 0, down, 400, 200}});
  check_frame(f[7], 220000, {{8, 0, up, 400, 200}});
}

TEST_CASE("protocol B: millimetres and normalised positions come from the axes") {
  auto f = decode_file(trace("synthetic/tracking-reuse.evemu"));
  const Contact& c = f[1].contacts[0];  // x = 110, y = 100 at 10 units/mm
  CHECK(c.x_mm == Approx(11.0));
  CHECK(c.y_mm == Approx(10.0));
  CHECK(c.nx == Approx(110.0 / 999));
  CHECK(c.ny == Approx(100.0 / 499));
}

TEST_CASE("more contacts than slots: the slot that does not exist is ignored") {
  Recording rec = read_recording(trace("synthetic/slot-overflow.evemu"));
  MtDecoder d(rec.device);
  std::vector<TouchFrame> f;
  for (auto& e : rec.events)
    if (auto fr = d.feed(e)) f.push_back(*fr);
  REQUIRE(f.size() == 3);
  check_frame(f[0], 0, {{1, 0, down, 100, 100}, {2, 1, down, 200, 200}});
  check_frame(f[1], 10000, {{1, 0, move, 120, 100}, {2, 1, move, 200, 200}});
  check_frame(f[2], 20000, {{1, 0, up, 120, 100}, {2, 1, up, 200, 200}});
  CHECK(d.ignored_slot_events() == 4);  // 3 in the first frame, 1 in the second
}

TEST_CASE("MT_TOOL_PALM contacts are flagged as palms") {
  auto f = decode_file(trace("synthetic/palm.evemu"));
  REQUIRE(f.size() == 3);
  check_frame(f[0], 0, {{10, 0, down, 100, 100, false}, {11, 1, down, 500, 400, true}});
  check_frame(f[1], 10000, {{10, 0, move, 100, 100, true}, {11, 1, move, 500, 400, true}});
  check_frame(f[2], 20000, {{10, 0, up, 100, 100, true}, {11, 1, up, 500, 400, true}});
}

TEST_CASE("SYN_DROPPED: the damaged frame is discarded and the touches resynchronised") {
  Recording rec = read_recording(trace("synthetic/syn-dropped.evemu"));
  MtDecoder d(rec.device);
  std::vector<TouchFrame> f;
  for (auto& e : rec.events)
    if (auto fr = d.feed(e)) f.push_back(*fr);
  REQUIRE(f.size() == 4);
  check_frame(f[0], 0, {{1, 0, down, 100, 100}, {2, 1, down, 200, 200}});
  // Nothing of the damaged frame is applied (x=130 is never seen), and no
  // touch is left stuck down: both end, cancelled.
  check_frame(f[1], 10000, {{1, 0, up, 100, 100, false, true}, {2, 1, up, 200, 200, false, true}});
  // Slot 0 carries on without a new tracking id: a new contact.
  check_frame(f[2], 20000, {{1, 0, down, 150, 100}});
  check_frame(f[3], 30000, {{1, 0, up, 150, 100}});
  CHECK(d.dropped_frames() == 1);
}

TEST_CASE("single-touch devices: BTN_TOUCH and ABS_X/ABS_Y give one contact in slot 0") {
  auto f = decode_file(trace("synthetic/single-touch.evemu"));
  REQUIRE(f.size() == 5);
  check_frame(f[0], 0, {{0, 0, down, 40, 20}});  // absolute timestamps start at 0
  check_frame(f[1], 16000, {{0, 0, move, 80, 20}});
  check_frame(f[2], 32000, {{0, 0, up, 80, 20}});
  check_frame(f[3], 500000, {{1, 0, down, 200, 100}});
  check_frame(f[4], 520000, {{1, 0, up, 200, 100}});
  CHECK(f[1].contacts[0].x_mm == Approx(20.0));  // 4 units/mm
}

TEST_CASE("protocol A: contacts are matched by nearest neighbour, whatever their order") {
  auto f = decode_file(trace("synthetic/protocol-a.evemu"));
  REQUIRE(f.size() == 4);
  REQUIRE(f[0].contacts.size() == 2);
  std::int32_t a = f[0].contacts[0].id, b = f[0].contacts[1].id;
  CHECK(a != b);
  CHECK(f[0].contacts[0].x == 100);
  CHECK(f[0].contacts[1].x == 900);
  // Frame 2 lists B first; the ids must follow the fingers, not the order.
  REQUIRE(f[1].contacts.size() == 2);
  for (const Contact& c : f[1].contacts) {
    CHECK(c.state == move);
    if (c.id == a) CHECK((c.x == 120 && c.y == 110));
    if (c.id == b) CHECK((c.x == 880 && c.y == 890));
  }
  // Frame 3: A lifted, B still there.
  REQUIRE(f[2].contacts.size() == 2);
  for (const Contact& c : f[2].contacts) CHECK(c.state == (c.id == a ? up : move));
  REQUIRE(f[3].contacts.size() == 1);
  CHECK(f[3].contacts[0].id == b);
  CHECK(f[3].contacts[0].state == up);
}

TEST_CASE("resolution 0: the nominal 24-inch surface, or the configured size") {
  Recording rec = read_recording(trace("synthetic/protocol-a.evemu"));
  MtDecoder nominal(rec.device);
  // 1000 x 1000 units, square, on a 609.6 mm diagonal.
  CHECK(nominal.surface().width_mm == Approx(609.6 / std::sqrt(2.0)));
  DecoderOptions opt;
  opt.surface_mm = {300, 200};
  MtDecoder sized(rec.device, opt);
  CHECK(sized.surface().width_mm == Approx(300));
  CHECK(sized.surface().height_mm == Approx(200));
  TouchFrame f;
  for (auto& e : rec.events)
    if (auto fr = sized.feed(e)) { f = *fr; break; }
  CHECK(f.contacts[0].x_mm == Approx(30.0));  // 100 of 1000 units across 300 mm
  CHECK(f.contacts[0].y_mm == Approx(20.0));
}

TEST_CASE("a device with no position axes is refused") {
  DeviceInfo keyboard;
  keyboard.name = "keyboard";
  keyboard.codes[EV_KEY] = {KEY_A};
  CHECK_THROWS_AS(MtDecoder(keyboard), InputError);
}

TEST_CASE("frames without touch data are not emitted") {
  Recording rec = read_recording(trace("synthetic/tracking-reuse.evemu"));
  MtDecoder d(rec.device);
  CHECK(d.feed({0, EV_ABS, ABS_MT_TRACKING_ID, 3}) == std::nullopt);
  REQUIRE(d.feed({0, EV_SYN, SYN_REPORT, 0}).has_value());
  // A frame with only MSC_TIMESTAMP, and an autorepeat report (value 1).
  CHECK_FALSE(d.feed({10, EV_MSC, MSC_TIMESTAMP, 100}).has_value());
  CHECK_FALSE(d.feed({10, EV_SYN, SYN_REPORT, 0}).has_value());
  CHECK_FALSE(d.feed({20, EV_KEY, KEY_A, 2}).has_value());
  CHECK_FALSE(d.feed({20, EV_SYN, SYN_REPORT, 1}).has_value());
  d.feed({30, EV_ABS, ABS_MT_POSITION_X, 5});
  auto f = d.feed({30, EV_SYN, SYN_REPORT, 0});
  REQUIRE(f.has_value());
  CHECK(f->contacts[0].x == 5);
}

TEST_CASE("a flood of random events never breaks the decoder") {
  Recording rec = read_recording(trace("synthetic/tracking-reuse.evemu"));
  for (bool protocol_a : {false, true}) {
    DeviceInfo dev = protocol_a ? read_recording(trace("synthetic/protocol-a.evemu")).device : rec.device;
    MtDecoder d(dev);
    std::uint32_t s = 12345;
    auto next = [&] { return s = s * 1664525u + 1013904223u; };
    std::size_t frames = 0;
    for (int i = 0; i < 200000; ++i) {
      RawEvent e;
      e.t_us = i;
      std::uint32_t r = next();
      switch (r % 7) {
        case 0: e = {i, EV_SYN, SYN_REPORT, 0}; break;
        case 1: e = {i, EV_ABS, ABS_MT_SLOT, static_cast<std::int32_t>(next() % 5) - 1}; break;
        case 2: e = {i, EV_ABS, ABS_MT_TRACKING_ID, static_cast<std::int32_t>(next() % 4) - 1}; break;
        case 3: e = {i, EV_SYN, static_cast<std::uint16_t>(next() % 4), 0}; break;
        default: e = {i, EV_ABS, static_cast<std::uint16_t>(ABS_MT_POSITION_X + next() % 3),
                      static_cast<std::int32_t>(next())}; break;
      }
      if (auto f = d.feed(e)) {
        ++frames;
        for (const Contact& c : f->contacts) {
          REQUIRE(c.nx >= 0);
          REQUIRE(c.nx <= 1);
          REQUIRE(c.ny >= 0);
          REQUIRE(c.ny <= 1);
        }
        // Ids are unique within a frame.
        for (std::size_t a = 0; a < f->contacts.size(); ++a)
          for (std::size_t b = a + 1; b < f->contacts.size(); ++b)
            REQUIRE(f->contacts[a].id != f->contacts[b].id);
      }
    }
    CHECK(frames > 1000);
  }
}

TEST_CASE("a slot keeps its tool type: a palm landing again is still a palm") {
  auto f = decode_file(trace("synthetic/palm-reused-slot.evemu"));
  REQUIRE(f.size() == 3);
  check_frame(f[0], 0, {{10, 0, down, 100, 100, true}});
  check_frame(f[1], 10000, {{10, 0, up, 100, 100, true}});
  check_frame(f[2], 20000, {{11, 0, down, 200, 100, true}});
}

TEST_CASE("SYN_DROPPED: the slot selection survives the drop; half-known positions wait") {
  auto f = decode_file(trace("synthetic/syn-dropped-slot.evemu"));
  REQUIRE(f.size() == 3);
  check_frame(f[0], 0, {{10, 0, down, 100, 100}});
  check_frame(f[1], 10000, {{10, 0, up, 100, 100, false, true}});
  // X=510 went to slot 1 (no Y ever known: not reported); slot 0 came back.
  check_frame(f[2], 30000, {{10, 0, down, 120, 100}});
}

TEST_CASE("protocol A: a dropped frame never reaches mtdev") {
  auto f = decode_file(trace("synthetic/protocol-a-dropped.evemu"));
  REQUIRE(f.size() == 3);
  for (const TouchFrame& fr : f) {
    REQUIRE(fr.contacts.size() == 1);
    CHECK(fr.contacts[0].x < 200);  // nothing from the damaged frame's (900, 900)
  }
  CHECK(f[2].contacts[0].x == 120);
}

TEST_CASE("protocol A: twenty contacts at once are all tracked") {
  auto f = decode_file(trace("synthetic/protocol-a-20-contacts.evemu"));
  REQUIRE(f.size() == 3);
  CHECK(f[0].contacts.size() == 20);
  CHECK(f[1].contacts.size() == 20);
  for (std::size_t k = 0; k < 20; ++k) CHECK(f[1].contacts[k].x == static_cast<int>(43 + 45 * k));
}

TEST_CASE("absurd axes: a full int32 range and a single-value axis") {
  auto f = decode_file(trace("synthetic/extreme-axes.evemu"));
  REQUIRE(f.size() == 2);
  const Contact& c = f[0].contacts[0];
  CHECK(c.nx == Approx(0.5).margin(1e-6));
  CHECK(c.ny == 0);
  CHECK(std::isfinite(c.x_mm));
  CHECK(c.x_mm > 0);
  CHECK(c.y_mm == 0);
}

TEST_CASE("a live device opened mid-touch: seeded slots land in the next frame") {
  Recording rec = read_recording(trace("synthetic/tracking-reuse.evemu"));
  MtDecoder d(rec.device);
  d.seed_slot(1, 42, 300, 200, false);
  d.feed({0, EV_ABS, ABS_MT_SLOT, 1});
  d.feed({0, EV_ABS, ABS_MT_POSITION_X, 310});
  auto f = d.feed({0, EV_SYN, SYN_REPORT, 0});
  REQUIRE(f);
  check_frame(*f, 0, {{42, 1, down, 310, 200}});
}
