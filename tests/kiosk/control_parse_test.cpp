// The control protocol's command parser: every verb, and what it refuses.
#include <catch2/catch.hpp>

#include <string_view>
#include <variant>

#include "daemon/control.h"

using namespace fandeck;
using Verb = ControlCommand::Verb;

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
