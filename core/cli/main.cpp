// mrpb: the command line. Thin: parses arguments, calls the core, prints.
#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"mrpb: benchmark mobile-robot local planners"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
