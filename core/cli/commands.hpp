// The subcommands of `mrpb`. Each is defined in its own file, <name>_command.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace mrpb::cli {

// Each registers its subcommand (options and callback) on the app.
void addScenariosCommand(CLI::App& app);
void addImportMrpbCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);

}  // namespace mrpb::cli
