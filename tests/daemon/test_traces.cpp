// Every real trace in tests/traces/: decoded frames checked against facts
// read off the recording by hand (sequences, most contacts at once, where
// each sequence starts and ends) and, frame by frame, against a peer:
// libinput's own `libinput analyze touch-down-state`.
#include <linux/input.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "daemon/protocol_a.h"
#include "trace_util.h"

using namespace fandeck;
using fandeck::test::decode_file;
using fandeck::test::run;
using fandeck::test::trace;

namespace {

struct Sequence {
  int x0, y0, x1, y1;  // first and last position, device units
};
struct Facts {
  const char* file;
  const char* desc;
  std::size_t max_contacts;
  std::vector<Sequence> sequences;  // in landing order
};

// Read off the E: lines of each file (tracking ids and positions per slot).
const std::vector<Facts> facts = {
    {"evemu-devices_atmel-maxtouch_1finger-drag-up-down.evemu", "", 1, {{361, 379, 382, 393}}},
    {"evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu", "", 1,
     {{340, 242, 340, 242}, {354, 228, 354, 228}, {357, 239, 357, 239}, {364, 255, 364, 255},
      {364, 251, 364, 251}, {345, 251, 345, 251}, {349, 250, 349, 250}, {349, 264, 349, 264},
      {373, 252, 373, 252}}},
    {"evemu-devices_atmel-maxtouch_2finger-touch-release.evemu", "", 2,
     {{539, 167, 538, 176}, {222, 306, 224, 312}}},
    {"evemu-devices_atmel-maxtouch_4finger-drag-down.evemu", "", 4,
     {{415, 107, 421, 287}, {133, 245, 142, 418}, {258, 115, 264, 295}, {639, 207, 647, 346}}},
    {"evemu-devices_dell-canvas-touch_multi.evemu", "", 5,
     {{8822, 21515, 8822, 21516}, {8211, 20694, 8211, 20694}, {8742, 26884, 8521, 24700},
      {9795, 24182, 10281, 23526}, {13527, 24542, 14262, 26327}, {11411, 22426, 11943, 24119},
      {23553, 10551, 21365, 11708}, {21843, 8249, 19987, 10312}, {19476, 8444, 18482, 11048},
      {25013, 16461, 22597, 15333}, {16870, 19981, 18337, 17031}, {11723, 21157, 16652, 13908}}},
    {"evemu-devices_ep0430m09_1finger-drag-up-down.evemu", "", 1, {{605, 136, 608, 126}}},
    {"evemu-devices_ep0430m09_2finger-scroll-down.evemu", "", 2, {{930, 547, 888, 216}, {458, 582, 407, 306}}},
    {"evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events", "evemu-devices_ntrig-multitouch.desc",
     2, {{1588, 6097, 1577, 6090}, {7197, 2070, 7164, 2197}}},
};

std::string desc_of(const Facts& f) { return *f.desc ? trace(f.desc) : std::string(); }

// The peer's table: "sec.usec | +rel s | + |   | ...", one row per change.
std::vector<std::pair<std::int64_t, std::vector<bool>>> parse_peer(const std::string& text) {
  std::vector<std::pair<std::int64_t, std::vector<bool>>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, '|');) cols.push_back(c);
    if (cols.size() < 3) continue;
    auto dot = cols[0].find('.');
    if (dot == std::string::npos) continue;
    std::int64_t t = std::stoll(cols[0].substr(0, dot)) * 1'000'000 + std::stoll(cols[0].substr(dot + 1));
    std::vector<bool> down;
    for (std::size_t i = 2; i < cols.size(); ++i) down.push_back(cols[i].find('+') != std::string::npos);
    rows.emplace_back(t, down);
  }
  return rows;
}

}  // namespace

TEST_CASE("real traces: sequences, most contacts at once, first and last positions") {
  for (const Facts& f : facts) {
    INFO(f.file);
    auto frames = decode_file(trace(f.file), desc_of(f));
    std::map<std::int32_t, Sequence> open;
    std::vector<Sequence> done;
    std::size_t most = 0;
    for (const TouchFrame& fr : frames) {
      std::size_t down = 0;
      for (const Contact& c : fr.contacts) {
        if (c.state == ContactState::down) {
          REQUIRE(open.count(c.id) == 0);
          open[c.id] = {c.x, c.y, c.x, c.y};
        }
        REQUIRE(open.count(c.id) == 1);  // never a move or up without its down
        open[c.id].x1 = c.x;
        open[c.id].y1 = c.y;
        if (c.state == ContactState::up) {
          done.push_back(open[c.id]);
          open.erase(c.id);
        } else {
          ++down;
        }
      }
      most = std::max(most, down);
    }
    CHECK(open.empty());  // every touch lifted by the end
    CHECK(most == f.max_contacts);
    // Landing order is the order of sequences in the table; `done` is lift order.
    REQUIRE(done.size() == f.sequences.size());
    for (const Sequence& want : f.sequences) {
      bool found = false;
      for (const Sequence& got : done)
        found |= got.x0 == want.x0 && got.y0 == want.y0 && got.x1 == want.x1 && got.y1 == want.y1;
      INFO("sequence from (" << want.x0 << ", " << want.y0 << ") to (" << want.x1 << ", " << want.y1 << ")");
      CHECK(found);
    }
  }
}

TEST_CASE("real traces: libinput analyze touch-down-state agrees on every frame") {
  const std::string peer = "/usr/libexec/libinput/libinput-analyze-touch-down-state";
  REQUIRE(::access(peer.c_str(), X_OK) == 0);  // Debian's libinput-tools
  for (const Facts& f : facts) {
    INFO(f.file);
    Recording rec = read_recording(trace(f.file), desc_of(f));
    // The peer reads slotted libinput recordings: protocol A goes through mtdev first.
    if (rec.device.is_protocol_a()) rec = to_protocol_b(rec);
    std::string yaml = "/tmp/fandeck-peer-" + std::to_string(::getpid()) + ".yaml";
    {
      std::ofstream out(yaml);
      write_libinput_record(rec, out);
    }
    auto r = run("/usr/bin/python3 " + peer + " " + yaml);
    std::remove(yaml.c_str());
    REQUIRE(r.status == 0);
    auto theirs = parse_peer(r.out);
    REQUIRE(theirs.size() >= 2);
    // Ours: the original recording through MtDecoder (protocol A through
    // its own mtdev path, not the converted file the peer reads).
    Recording original = read_recording(trace(f.file), desc_of(f));
    auto ours = fandeck::test::slot_states(decode_all(original.device, original.events), rec.device.slot_count());
    // The peer prints the slots it saw used (at least 5); compare those.
    const std::size_t cols = theirs.front().second.size();
    for (auto& [t, down] : ours) {
      for (std::size_t s = cols; s < down.size(); ++s) REQUIRE_FALSE(down[s]);
      down.resize(cols);
    }
    REQUIRE(ours.size() == theirs.size());
    for (std::size_t i = 0; i < ours.size(); ++i) {
      INFO("change " << i << " at " << theirs[i].first << " us");
      REQUIRE(ours[i].first == theirs[i].first);
      REQUIRE(ours[i].second == theirs[i].second);
    }
  }
}

TEST_CASE("fandeck convert writes what the peer reads") {
  auto r = run(std::string(FANDECK_BIN) + " convert --slots " +
               trace("evemu-devices_ntrig-multitouch_2finger-touch-release_protoA.events") + " --desc " +
               trace("evemu-devices_ntrig-multitouch.desc"));
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("# libinput record\nversion: 1\n", 0) == 0);
  CHECK_THAT(r.out, Catch::Contains("- [0, 0, 3, 57, 0]"));  // mtdev's tracking ids
  CHECK_THAT(r.out, Catch::Contains(", 3, 47, 1]"));          // and slots
}
