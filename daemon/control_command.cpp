#include "daemon/control_command.h"

#include <charconv>
#include <vector>

namespace fandeck {
namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Quoted back in an error reply: short, printable ASCII only.
std::string shown(std::string_view word) {
  std::string out;
  for (char c : word.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (word.size() > 40) out += "...";
  return out;
}

// `table N COMMAND`: COMMAND, on table N.
std::variant<ControlCommand, std::string> on_table(std::string_view line, const std::vector<std::string_view>& w) {
  int table = -1;
  auto [p, ec] = w.size() > 1 ? std::from_chars(w[1].data(), w[1].data() + w[1].size(), table)
                              : std::from_chars_result{nullptr, std::errc::invalid_argument};
  if (w.size() < 3 || ec != std::errc() || p != w[1].data() + w[1].size() || table < 0 || w[2] == "table")
    return std::string("usage: table N COMMAND");
  auto r = parse_control_command(line.substr(static_cast<std::size_t>(w[2].data() - line.data())));
  if (auto* cmd = std::get_if<ControlCommand>(&r)) cmd->table = table;
  return r;
}

}  // namespace

std::variant<ControlCommand, std::string> parse_control_command(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  for (char c : line) {
    if (c == '\0') return std::string("malformed command (NUL byte)");
  }
  const std::vector<std::string_view> w = split_words(line);
  if (w.empty()) return std::string("empty command");
  if (w[0] == "table") return on_table(line, w);
  using Verb = ControlCommand::Verb;
  ControlCommand cmd;
  const std::string_view verb = w[0];
  auto arity = [&](std::size_t n, const char* usage) -> std::string {
    return w.size() == n + 1 ? std::string() : std::string("usage: ") + usage;
  };
  std::string error;
  if (verb == "open" || verb == "close" || verb == "state" || verb == "reload" ||
      verb == "subscribe" || verb == "metrics") {
    cmd.verb = verb == "open"    ? Verb::open
               : verb == "close" ? Verb::close
               : verb == "state" ? Verb::state
               : verb == "reload" ? Verb::reload
               : verb == "metrics" ? Verb::metrics
                                  : Verb::subscribe;
    error = arity(0, std::string(verb).c_str());
  } else if (verb == "lock" || verb == "grid" || verb == "magic") {
    cmd.verb = verb == "lock" ? Verb::lock : verb == "grid" ? Verb::grid : Verb::magic;
    const char* usage = verb == "lock" ? "lock on|off" : verb == "grid" ? "grid on|off" : "magic on|off";
    error = arity(1, usage);
    if (error.empty()) {
      if (w[1] == "on") {
        cmd.on = true;
      } else if (w[1] != "off") {
        error = std::string("usage: ") + usage;
      }
    }
  } else if (verb == "reorient") {
    cmd.verb = Verb::reorient;
    error = arity(1, "reorient ID");
    if (error.empty()) {
      const char* b = w[1].data();
      const char* e = b + w[1].size();
      auto [p, ec] = std::from_chars(b, e, cmd.id);
      if (ec != std::errc() || p != e) error = "reorient: not a blade id: '" + shown(w[1]) + "'";
    }
  } else if (verb == "screenshot") {
    cmd.verb = Verb::screenshot;
    error = arity(1, "screenshot PATH");
    if (error.empty()) {
      cmd.path = std::string(w[1]);
      if (cmd.path[0] != '/') error = "screenshot: PATH must be absolute";
    }
  } else {
    error = "unknown command '" + shown(verb) + "'";
  }
  if (!error.empty()) return error;
  return cmd;
}

}  // namespace fandeck
