// TUIO 1.1 out: `fandeck replay --tuio` to a loopback liblo server that
// decodes the bundles.
#include <lo/lo.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <map>
#include <vector>

#include "daemon/config.h"
#include "trace_util.h"

using namespace fandeck;

namespace {

struct Bundle {
  std::string source;
  std::vector<int> alive;
  std::map<int, std::array<float, 5>> set;  // session -> x y X Y m
  int fseq = -1, messages = 0;
};

struct Listener {
  lo_server server = lo_server_new_with_proto(nullptr, LO_UDP, nullptr);  // any free port
  std::vector<Bundle> bundles;
  bool inside = false;
  Listener() {
    lo_server_add_bundle_handlers(
        server, [](lo_timetag, void* u) { auto* l = static_cast<Listener*>(u); l->bundles.emplace_back(); l->inside = true; return 0; },
        [](void* u) { static_cast<Listener*>(u)->inside = false; return 0; }, this);
    lo_server_add_method(server, "/tuio/2Dcur", nullptr, &Listener::message, this);
  }
  ~Listener() { lo_server_free(server); }
  int port() const { return lo_server_get_port(server); }
  // liblo packs arguments 4-byte aligned, not as its 8-byte union: copy them out.
  static std::int32_t int_at(lo_arg* a) { std::int32_t v; std::memcpy(&v, a, sizeof v); return v; }
  static float float_at(lo_arg* a) { float v; std::memcpy(&v, a, sizeof v); return v; }
  static int message(const char*, const char* types, lo_arg** argv, int argc, lo_message, void* u) {
    auto* l = static_cast<Listener*>(u);
    REQUIRE(l->inside);  // every message comes in a bundle
    Bundle& b = l->bundles.back();
    ++b.messages;
    const std::string cmd = reinterpret_cast<const char*>(argv[0]);
    const std::string t = types;
    if (cmd == "source") b.source = reinterpret_cast<const char*>(argv[1]);
    if (cmd == "alive")
      for (int i = 1; i < argc; ++i) { REQUIRE(t[i] == 'i'); b.alive.push_back(int_at(argv[i])); }
    if (cmd == "set") {
      REQUIRE(t == "sifffff");
      b.set[int_at(argv[1])] = {float_at(argv[2]), float_at(argv[3]), float_at(argv[4]), float_at(argv[5]), float_at(argv[6])};
    }
    if (cmd == "fseq") b.fseq = int_at(argv[1]);
    return 0;
  }
  void drain() {
    while (lo_server_recv_noblock(server, 0) > 0) {}
  }
};

}  // namespace

TEST_CASE("fandeck replay --tuio sends every touch frame as a TUIO 1.1 bundle: ids, alive, positions, fseq") {
  const std::string file = fandeck::test::trace("evemu-devices_atmel-maxtouch_2finger-touch-release.evemu");
  const auto frames = fandeck::test::decode_file(file);
  REQUIRE(frames.size() < 400);  // every datagram waits in the socket buffer
  Listener l;
  REQUIRE(l.port() > 0);
  auto r = fandeck::test::run(std::string(FANDECK_BIN) + " replay " + file + " --headless --fast --tuio 127.0.0.1:" +
                              std::to_string(l.port()));
  REQUIRE(r.status == 0);
  l.drain();
  REQUIRE(l.bundles.size() == frames.size());
  std::map<std::int32_t, int> session_of;  // contact id -> session id
  int last_fseq = 0;
  std::set<int> sessions;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    INFO("frame " << i);
    const Bundle& b = l.bundles[i];
    CHECK(b.source.rfind("fandeck@", 0) == 0);
    CHECK(b.fseq > last_fseq);
    last_fseq = b.fseq;
    std::vector<int> want_alive;
    for (const Contact& c : frames[i].contacts) {
      if (c.state == ContactState::up) { session_of.erase(c.id); continue; }
      // The session whose position is this contact's.
      int found = -1;
      for (auto& [s, v] : b.set)
        if (std::abs(v[0] - c.nx) < 1e-4 && std::abs(v[1] - c.ny) < 1e-4) found = s;
      REQUIRE(found > 0);
      if (c.state == ContactState::down) {
        CHECK(sessions.insert(found).second);  // a new finger, a new session id
        session_of[c.id] = found;
      }
      CHECK(session_of[c.id] == found);
      want_alive.push_back(found);
    }
    std::sort(want_alive.begin(), want_alive.end());
    std::vector<int> alive = b.alive;
    std::sort(alive.begin(), alive.end());
    CHECK(alive == want_alive);
    CHECK(b.set.size() == want_alive.size());
  }
  CHECK(sessions.size() >= 2);
}

TEST_CASE("[tuio] target is checked") {
  CHECK(parse_config("[tuio]\ntarget = \"10.0.0.5:3333\"\n", "t.toml"));
  CHECK(parse_config("[tuio]\ntarget = \"10.0.0.5\"\n", "t.toml").error ==
        "t.toml:2: tuio.target: expected \"host:port\" with a port from 1 to 65535, got \"10.0.0.5\"");
  CHECK_FALSE(parse_config("[tuio]\ntarget = \"h:0\"\n", "t.toml"));
  CHECK(fandeck::test::run(std::string(FANDECK_BIN) + " replay " +
                           fandeck::test::trace("evemu-devices_atmel-maxtouch_1finger-fast-taps.evemu") +
                           " --headless --fast --tuio nohost").status == 2);
}
