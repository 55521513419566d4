// mrpb: the command line. Thin: parses arguments, calls the core, prints.
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mrpb: benchmark mobile-robot local planners"};
  app.require_subcommand(1);
  mrpb::cli::addScenariosCommand(app);
  mrpb::cli::addImportMrpbCommand(app);
  mrpb::cli::addGenerateCommand(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
