// mrpb: the command line. Thin: parses arguments, calls the core, prints.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "commands.hpp"
#include "mrpb/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"mrpb: benchmark mobile-robot local planners (MRPB 1.0 metrics, C-ABI plugins)"};
  app.require_subcommand(1);
  app.failure_message(CLI::FailureMessage::help);
  mrpb::cli::addScenariosCommand(app);
  mrpb::cli::addImportMrpbCommand(app);
  mrpb::cli::addGenerateCommand(app);
  mrpb::cli::addPluginsCommand(app);
  mrpb::cli::addRunCommand(app);
  mrpb::cli::addRecordCommand(app);
  mrpb::cli::addSuiteCommand(app);
  mrpb::cli::addReportCommand(app);
  mrpb::cli::addMergeCommand(app);
  mrpb::cli::addExportOmplCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const mrpb::Error& e) {
    std::fprintf(stderr, "mrpb: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
