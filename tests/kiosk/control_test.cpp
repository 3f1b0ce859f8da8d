#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "daemon/control.h"

using namespace fandeck;
using json = nlohmann::json;
namespace fs = std::filesystem;
using Verb = ControlCommand::Verb;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "fandeck-ctl-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// Records what it was asked and answers like a daemon would.
struct Recorder : ControlHandler {
  std::vector<ControlCommand> seen;
  json handle(const ControlCommand& c) override {
    seen.push_back(c);
    if (c.verb == Verb::reorient && c.id == 99) return {{"ok", false}, {"error", "no blade 99"}};
    if (c.verb == Verb::screenshot && c.path == "/throw") throw std::runtime_error("disk full");
    if (c.verb == Verb::state) return {{"fan", {{"open", 0.5}, {"label", "Gr\xc3\xbcn \"x\""}}}};
    return json::object();
  }
};

int connect_to(const std::string& path) {
  const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
  REQUIRE(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  return fd;
}

void send_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL);
    REQUIRE(n > 0);
    off += static_cast<std::size_t>(n);
  }
}

struct Fixture {
  TempDir dir;
  std::string path = (dir.path / "control").string();
  ControlLimits limits;
  std::unique_ptr<ControlServer> server;
  Recorder handler;
  std::int64_t now = 1000;
  std::map<int, std::string> pending;  // bytes read but not yet returned, per client

  explicit Fixture(ControlLimits l = {}) : limits(l) {
    server = std::make_unique<ControlServer>(path, limits);
  }
  void pump(int rounds = 1) {
    for (int i = 0; i < rounds; ++i) server->poll_once(0, now, handler);
  }
  // Pumps the server until the client has a whole line; "" if the server hung up.
  std::string read_line(int fd) {
    std::string& buf = pending[fd];
    for (int i = 0; i < 500; ++i) {
      const auto nl = buf.find('\n');
      if (nl != std::string::npos) {
        std::string line = buf.substr(0, nl);
        buf.erase(0, nl + 1);
        return line;
      }
      pump();
      char chunk[65536];
      const ssize_t n = recv(fd, chunk, sizeof chunk, MSG_DONTWAIT);
      if (n == 0) return "";
      if (n > 0) buf.append(chunk, static_cast<std::size_t>(n));
    }
    FAIL("no reply");
    return "";
  }
  json ask(int fd, const std::string& line) {
    send_all(fd, line + "\n");
    const std::string reply = read_line(fd);
    INFO(line << " -> " << reply);
    REQUIRE(!reply.empty());
    return json::parse(reply);
  }
  bool hung_up(int fd) {
    for (int i = 0; i < 50; ++i) {
      pump();
      char c[65536];
      const ssize_t n = recv(fd, c, sizeof c, MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno == ECONNRESET)) return true;
    }
    return false;
  }
};

}  // namespace

TEST_CASE("control: parse every verb") {
  auto ok = [](std::string_view line) {
    auto r = parse_control_command(line);
    INFO(line);
    REQUIRE(std::holds_alternative<ControlCommand>(r));
    return std::get<ControlCommand>(r);
  };
  CHECK(ok("open").verb == Verb::open);
  CHECK(ok("close").verb == Verb::close);
  CHECK(ok("lock on").on);
  CHECK_FALSE(ok("lock off").on);
  CHECK(ok("grid\ton").verb == Verb::grid);
  CHECK(ok("magic off").verb == Verb::magic);
  CHECK_FALSE(ok("magic off").on);
  CHECK(ok("magic on").on);
  CHECK(ok("  reorient   -1 \r").id == -1);
  CHECK(ok("reorient 7").id == 7);
  CHECK(ok("state").verb == Verb::state);
  CHECK(ok("screenshot /tmp/a.png").path == "/tmp/a.png");
  CHECK(ok("reload").verb == Verb::reload);
  CHECK(ok("subscribe").verb == Verb::subscribe);
  CHECK(ok("grid on").table == 0);
  CHECK(ok("table 1 grid on").table == 1);
  CHECK(ok("table 1 grid on").on);
  CHECK(ok(" table\t2  reorient 3").id == 3);
  CHECK(ok("table 0 state").verb == Verb::state);

  auto bad = [](std::string_view line) {
    auto r = parse_control_command(line);
    REQUIRE(std::holds_alternative<std::string>(r));
    return std::get<std::string>(r);
  };
  CHECK(bad("") == "empty command");
  CHECK(bad("fly") == "unknown command 'fly'");
  CHECK(bad("OPEN") == "unknown command 'OPEN'");
  CHECK(bad("lock") == "usage: lock on|off");
  CHECK(bad("lock maybe") == "usage: lock on|off");
  CHECK(bad("grid on off") == "usage: grid on|off");
  CHECK(bad("magic") == "usage: magic on|off");
  CHECK(bad("magic maybe") == "usage: magic on|off");
  CHECK(bad("reorient x") == "reorient: not a blade id: 'x'");
  CHECK(bad("reorient 99999999999") == "reorient: not a blade id: '99999999999'");
  CHECK(bad("state now") == "usage: state");
  CHECK(bad("screenshot shot.png") == "screenshot: PATH must be absolute");
  CHECK(bad(std::string_view("open\0", 5)) == "malformed command (NUL byte)");
  CHECK(bad("\x01\xff") == "unknown command '\?\?'");
  CHECK(bad("table") == "usage: table N COMMAND");
  CHECK(bad("table 1") == "usage: table N COMMAND");
  CHECK(bad("table x open") == "usage: table N COMMAND");
  CHECK(bad("table -1 open") == "usage: table N COMMAND");
  CHECK(bad("table 1 table 2 open") == "usage: table N COMMAND");
  CHECK(bad("table 1 lock maybe") == "usage: lock on|off");
}

TEST_CASE("control: good commands reach the handler and get a one-line JSON reply") {
  Fixture f;
  const int c = f.server ? connect_to(f.path) : -1;
  json r = f.ask(c, "open");
  CHECK(r == json{{"ok", true}});
  r = f.ask(c, "lock on");
  CHECK(r["ok"] == true);
  r = f.ask(c, "state");
  CHECK(r["ok"] == true);
  CHECK(r["fan"]["open"] == 0.5);
  CHECK(r["fan"]["label"] == "Gr\xc3\xbcn \"x\"");
  r = f.ask(c, "reorient 99");
  CHECK(r == json{{"ok", false}, {"error", "no blade 99"}});
  r = f.ask(c, "screenshot /throw");
  CHECK(r == json{{"ok", false}, {"error", "disk full"}});
  REQUIRE(f.handler.seen.size() == 5);
  CHECK(f.handler.seen[0].verb == Verb::open);
  CHECK(f.handler.seen[1].verb == Verb::lock);
  CHECK(f.handler.seen[1].on);
  CHECK(f.handler.seen[3].id == 99);
  close(c);
}

TEST_CASE("control: pipelined commands are answered in order, CRLF accepted") {
  Fixture f;
  const int c = connect_to(f.path);
  send_all(c, "open\r\ngrid on\nclose\n");
  CHECK(json::parse(f.read_line(c))["ok"] == true);
  CHECK(json::parse(f.read_line(c))["ok"] == true);
  CHECK(json::parse(f.read_line(c))["ok"] == true);
  REQUIRE(f.handler.seen.size() == 3);
  CHECK(f.handler.seen[0].verb == Verb::open);
  CHECK(f.handler.seen[1].verb == Verb::grid);
  CHECK(f.handler.seen[2].verb == Verb::close);
  close(c);
}

TEST_CASE("control: bad commands get an error reply and the client stays") {
  Fixture f;
  const int c = connect_to(f.path);
  CHECK(f.ask(c, "fly") == json{{"ok", false}, {"error", "unknown command 'fly'"}});
  CHECK(f.ask(c, "") == json{{"ok", false}, {"error", "empty command"}});
  CHECK(f.ask(c, "lock maybe") == json{{"ok", false}, {"error", "usage: lock on|off"}});
  CHECK(f.handler.seen.empty());
  CHECK(f.ask(c, "close")["ok"] == true);
  CHECK(f.server->client_count() == 1);
  close(c);
}

TEST_CASE("control: binary garbage never crashes the server") {
  Fixture f;
  const int c = connect_to(f.path);
  std::string junk;
  for (int i = 0; i < 3000; ++i) junk += static_cast<char>((i * 97 + 13) % 256);
  junk += "\nstate\n";
  send_all(c, junk);
  std::string last;
  for (std::string line; !(line = f.read_line(c)).empty();) {
    CHECK_NOTHROW(json::parse(line));
    last = line;
    if (json::parse(line).value("ok", false)) break;
  }
  CHECK(json::parse(last)["fan"]["open"] == 0.5);
  close(c);
}

TEST_CASE("control: an oversized command gets an error and the client is dropped") {
  Fixture f;
  SECTION("with a newline") {
    const int c = connect_to(f.path);
    send_all(c, std::string(5000, 'a') + "\n");
    CHECK(json::parse(f.read_line(c)) ==
          json{{"ok", false}, {"error", "command longer than 4096 bytes"}});
    CHECK(f.hung_up(c));
    close(c);
  }
  SECTION("never ending") {
    const int c = connect_to(f.path);
    send_all(c, std::string(20000, 'b'));
    CHECK(json::parse(f.read_line(c))["error"] == "command longer than 4096 bytes");
    CHECK(f.hung_up(c));
    close(c);
  }
  SECTION("exactly at the limit is still a command") {
    const int c = connect_to(f.path);
    json r = f.ask(c, std::string(4096, 'c'));
    CHECK(r["ok"] == false);
    CHECK(r["error"] == "unknown command 'cccccccccccccccccccccccccccccccccccccccc...'");
    CHECK(f.ask(c, "open")["ok"] == true);
    close(c);
  }
  CHECK(f.handler.seen.size() <= 1);
}

TEST_CASE("control: clients that connect and stall are dropped after the idle timeout") {
  ControlLimits l;
  l.idle_ms = 2000;
  Fixture f(l);
  const int silent = connect_to(f.path);
  const int partial = connect_to(f.path);
  const int active = connect_to(f.path);
  const int watcher = connect_to(f.path);
  send_all(partial, "sta");
  f.pump(3);
  REQUIRE(f.server->client_count() == 4);
  CHECK(f.ask(watcher, "subscribe") == json{{"ok", true}, {"subscribed", true}});
  CHECK(f.server->next_timeout_ms(f.now) == 2000);

  f.now += 1500;
  CHECK(f.ask(active, "open")["ok"] == true);  // activity restarts its clock
  f.now += 600;                                // silent and partial: 2100 ms idle
  f.pump(2);
  CHECK(f.server->client_count() == 2);
  CHECK(json::parse(f.read_line(silent))["error"] == "idle timeout");
  CHECK(f.hung_up(silent));
  CHECK(json::parse(f.read_line(partial))["error"] == "idle timeout");

  f.now += 5000;  // subscribers only listen: never idle
  f.pump(2);
  CHECK(f.server->subscriber_count() == 1);
  CHECK(f.server->client_count() == 1);
  close(silent);
  close(partial);
  close(active);
  close(watcher);
}

TEST_CASE("control: subscribe streams published lines to subscribers only") {
  Fixture f;
  const int sub = connect_to(f.path);
  const int plain = connect_to(f.path);
  CHECK(f.ask(sub, "subscribe")["subscribed"] == true);
  CHECK(f.ask(plain, "open")["ok"] == true);
  f.server->publish(R"({"gesture":"tap","x":10,"y":20})", f.now);
  f.server->publish(R"({"gesture":"flick","vx":1.5})", f.now);
  CHECK(f.read_line(sub) == R"({"gesture":"tap","x":10,"y":20})");
  CHECK(f.read_line(sub) == R"({"gesture":"flick","vx":1.5})");
  // The plain client's next line is the reply to its next command, nothing streamed.
  CHECK(f.ask(plain, "close") == json{{"ok", true}});
  // A subscriber may still send commands.
  CHECK(f.ask(sub, "state")["fan"]["open"] == 0.5);
  close(sub);
  close(plain);
}

TEST_CASE("control: a subscriber that stops reading is dropped, others keep up") {
  ControlLimits l;
  l.max_outbound = 64 * 1024;
  Fixture f(l);
  const int slow = connect_to(f.path);
  const int fast = connect_to(f.path);
  CHECK(f.ask(slow, "subscribe")["ok"] == true);
  CHECK(f.ask(fast, "subscribe")["ok"] == true);
  const std::string event = R"({"gesture":"drag","pad":")" + std::string(1000, 'x') + "\"}";
  std::size_t received = 0;
  std::string buf;
  for (int i = 0; i < 4000; ++i) {  // 4 MB: far more than the kernel buffers
    f.server->publish(event, f.now);
    f.pump();
    char chunk[65536];
    for (ssize_t n; (n = recv(fast, chunk, sizeof chunk, MSG_DONTWAIT)) > 0;) {
      buf.append(chunk, static_cast<std::size_t>(n));
    }
    for (std::size_t nl; (nl = buf.find('\n')) != std::string::npos; buf.erase(0, nl + 1)) {
      CHECK(buf.compare(0, nl, event) == 0);
      ++received;
    }
  }
  CHECK(f.server->subscriber_count() == 1);  // the slow one is gone
  CHECK(f.hung_up(slow));
  f.pump(3);
  char chunk[65536];
  for (ssize_t n; (n = recv(fast, chunk, sizeof chunk, MSG_DONTWAIT)) > 0;) {
    buf.append(chunk, static_cast<std::size_t>(n));
  }
  for (std::size_t nl; (nl = buf.find('\n')) != std::string::npos; buf.erase(0, nl + 1)) ++received;
  CHECK(received == 4000);
  close(slow);
  close(fast);
}

TEST_CASE("control: output that makes no progress is dropped after the write timeout") {
  ControlLimits l;
  l.max_outbound = 64 * 1024 * 1024;  // the buffer bound is not what drops it here
  l.write_stall_ms = 3000;
  Fixture f(l);
  const int stuck = connect_to(f.path);
  CHECK(f.ask(stuck, "subscribe")["ok"] == true);
  const std::string event = R"({"gesture":"hold","pad":")" + std::string(4000, 'y') + "\"}";
  for (int i = 0; i < 2000; ++i) f.server->publish(event, f.now);  // 8 MB: more than the kernel holds
  f.pump(2);
  CHECK(f.server->client_count() == 1);
  CHECK(f.server->next_timeout_ms(f.now) == 3000);
  f.now += 2999;
  f.pump();
  CHECK(f.server->client_count() == 1);
  f.now += 1;
  f.pump();
  CHECK(f.server->client_count() == 0);
  close(stuck);
}

TEST_CASE("control: a client that hangs up before its reply does no harm") {
  Fixture f;
  const int c = connect_to(f.path);
  send_all(c, "state\nstate\nstate\n");
  close(c);
  f.pump(5);
  CHECK(f.server->client_count() == 0);
  const int d = connect_to(f.path);
  CHECK(f.ask(d, "open")["ok"] == true);
  close(d);
}

TEST_CASE("control: many clients at once, and a bound on how many") {
  Fixture f;
  std::vector<int> clients;
  for (std::size_t i = 0; i < f.limits.max_clients; ++i) {
    clients.push_back(connect_to(f.path));
    f.pump();  // accept as we go: connect() blocks once the listen backlog is full
  }
  for (int c : clients) send_all(c, "state\n");
  for (int c : clients) CHECK(json::parse(f.read_line(c))["fan"]["open"] == 0.5);
  CHECK(f.server->client_count() == f.limits.max_clients);
  const int extra = connect_to(f.path);
  CHECK(json::parse(f.read_line(extra)) == json{{"ok", false}, {"error", "too many clients"}});
  CHECK(f.hung_up(extra));
  close(extra);
  close(clients.back());
  clients.pop_back();
  f.pump(3);
  const int again = connect_to(f.path);
  CHECK(f.ask(again, "open")["ok"] == true);
  close(again);
  for (int c : clients) close(c);
}

TEST_CASE("control: the socket file is mode 0660 and handled with care") {
  TempDir dir;
  const std::string path = (dir.path / "control").string();
  {
    ControlServer server(path);
    struct stat st;
    REQUIRE(stat(path.c_str(), &st) == 0);
    CHECK(S_ISSOCK(st.st_mode));
    CHECK((st.st_mode & 07777) == 0660);
    // A live server is not replaced.
    CHECK_THROWS_WITH(ControlServer(path), path + ": in use by another server");
  }
  CHECK_FALSE(fs::exists(path));  // unlinked on destruction

  // A stale socket (its server died without unlinking) is replaced.
  {
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
    REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    close(fd);
  }
  CHECK_NOTHROW(ControlServer(path));

  // Anything else at that path is left alone.
  const std::string file = (dir.path / "notes.txt").string();
  std::ofstream(file) << "keep me";
  CHECK_THROWS_WITH(ControlServer(file), file + ": exists and is not a socket");
  CHECK(fs::file_size(file) == 7);
  CHECK_THROWS_WITH(ControlServer(std::string(200, 'x')),
                    Catch::Contains("longer than 107 bytes"));
}

TEST_CASE("fandeck ctl: sends one command and prints the reply") {
  TempDir dir;
  const std::string path = (dir.path / "control").string();
  ControlServer server(path);
  std::atomic<bool> stop{false};
  std::thread loop([&] {
    Recorder handler;
    while (!stop) {
      const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::steady_clock::now().time_since_epoch())
                          .count();
      server.poll_once(10, ms, handler);
    }
  });
  std::ostringstream out, err;
  CHECK(ctl_command(path, {"state"}, out, err) == 0);
  CHECK(json::parse(out.str())["fan"]["open"] == 0.5);
  CHECK(err.str().empty());

  std::ostringstream out2, err2;
  CHECK(ctl_command(path, {"lock", "maybe"}, out2, err2) == 1);
  CHECK(out2.str() == "{\"error\":\"usage: lock on|off\",\"ok\":false}\n");

  std::ostringstream out3, err3;
  CHECK(ctl_command(path, {"open\nclose"}, out3, err3) == 2);
  CHECK(ctl_command(path, {}, out3, err3) == 2);
  stop = true;
  loop.join();

  std::ostringstream out4, err4;
  CHECK(ctl_command((dir.path / "absent").string(), {"state"}, out4, err4) == 2);
  CHECK(err4.str() == (dir.path / "absent").string() +
                          ": cannot connect: No such file or directory\n");
}
