// fandeck config check FILE | fandeck ctl [--control PATH] CMD...
#include <iostream>

#include "daemon/commands.h"
#include "daemon/config.h"
#include "daemon/control.h"

namespace fandeck {

void add_kiosk_commands(CLI::App& app, int* result) {
  static std::string config_path;
  auto* config = app.add_subcommand("config", "Configuration tools");
  config->require_subcommand(1);
  auto* check = config->add_subcommand("check", "Check a configuration file; prints FILE: ok or path:line: reason");
  check->add_option("FILE", config_path, "the TOML file")->required();
  check->callback([result] {
    *result = config_check_command(config_path, std::cout, std::cerr) == 0 ? exit_ok : exit_bad_input;
  });

  static std::string socket = default_config().control.socket;
  auto* ctl = app.add_subcommand("ctl", "Send a command to the running daemon's control socket: open | close | "
                                        "lock on|off | grid on|off | reorient ID | state | screenshot PATH | reload | subscribe");
  ctl->add_option("--control", socket, "control socket path");
  // Everything after the options is the command, even "reorient -1".
  ctl->prefix_command();
  ctl->callback([result, ctl] {
    std::vector<std::string> words = ctl->remaining();
    if (words.empty()) {
      std::cerr << "fandeck ctl: no command given\n";
      *result = exit_failure;
      return;
    }
    *result = ctl_command(socket, words, std::cout, std::cerr);
  });
}

}  // namespace fandeck
