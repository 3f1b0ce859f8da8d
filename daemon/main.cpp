#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"fandeck: touch-table fan deck"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
