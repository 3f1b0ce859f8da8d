// fandeck config check FILE | fandeck ctl [--control PATH] CMD...
#include <iostream>

#include "daemon/calibrate.h"
#include "daemon/cli_input.h"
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

  static CalibrateOptions cal;
  static InputArgs cal_input;
  auto* calibrate = app.add_subcommand("calibrate", "Tap five targets; fit the touchscreen's calibration matrix "
                                                    "(prints the udev line, or --write FILE)");
  calibrate->add_option("--replay", cal_input.path, "fit from a recording of the five taps; prints {\"matrix\":[...],\"residual_mm\":...}");
  calibrate->add_option("--desc", cal_input.desc, "evemu .desc file of a split --replay recording");
  calibrate->add_option("--write", cal.write_path, "put the matrix into FILE's [touch] calibration");
  calibrate->add_option("--config", cal.config_path, "display and touch settings (default: the installed file)");
  calibrate->add_flag("--window", cal.window, "a window instead of full screen");
  calibrate->callback([result] {
    *result = cal_input.path.empty() ? calibrate_live(cal, std::cout, std::cerr)
                                     : calibrate_replay(cal_input, cal.write_path, std::cout, std::cerr);
  });

  static std::string socket = default_config().control.socket;
  auto* ctl = app.add_subcommand("ctl", "Send a command to the running daemon's control socket: open | close | "
                                        "lock on|off | grid on|off | magic on|off | reorient ID | state | screenshot PATH | reload | subscribe | metrics; "
                                        "`table N CMD` acts on table N");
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
