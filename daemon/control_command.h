// ControlCommand: one line of the control socket protocol, parsed.
//
//   open | close | lock on|off | grid on|off | magic on|off | reorient ID | state
//   | screenshot PATH | reload | subscribe | metrics
//
// Any of them may start with `table N`: it acts on table N ([[table]]
// order) instead of table 0.
//
// Words are separated by spaces or tabs; a trailing '\r' is ignored.
#pragma once

#include <string>
#include <string_view>
#include <variant>

namespace fandeck {

struct ControlCommand {
  enum class Verb { open, close, lock, grid, magic, reorient, state, screenshot, reload, subscribe, metrics };
  Verb verb = Verb::state;
  bool on = false;      // lock, grid, magic
  int id = 0;           // reorient: the blade id
  std::string path;     // screenshot: where to write the PNG
  int table = 0;        // `table N ...`: which table it acts on
};

// The command, or a one-line reason for the error reply.
std::variant<ControlCommand, std::string> parse_control_command(std::string_view line);

}  // namespace fandeck
