// The subcommands of `mrpb`. Each is defined in its own file, <name>_command.cpp, and registers
// its options and callback on the app; callbacks throw mrpb::Error on bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace mrpb::cli {

void addPluginsCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addRecordCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addSuiteCommand(CLI::App& app);
void addMergeCommand(CLI::App& app);
void addScenariosCommand(CLI::App& app);
void addPresetsCommand(CLI::App& app);
void addImportMrpbCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addExportOmplCommand(CLI::App& app);

}  // namespace mrpb::cli
