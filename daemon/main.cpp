// fandeck: the touch-table fan deck. See README.md and DESIGN.md.
#include <iostream>

#include "daemon/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"fandeck: a touch-table fan deck (gesture daemon + UI physics)"};
  app.require_subcommand(1);
  int result = fandeck::exit_ok;
  fandeck::add_input_commands(app, &result);
  fandeck::add_gesture_commands(app, &result);
  fandeck::add_kiosk_commands(app, &result);
  fandeck::add_pipeline_commands(app, &result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : fandeck::exit_failure;
  } catch (const std::exception& e) {
    std::cerr << "fandeck: " << e.what() << "\n";
    return fandeck::exit_failure;
  }
  return result;
}
