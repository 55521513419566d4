// The subcommands of `mrpb`. Each is defined in its own file, <name>_command.cpp, and registers
// its options and callback on the app; callbacks throw mrpb::Error on bad input.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "mrpb/sandbox.hpp"
#include "mrpb/suite.hpp"

namespace mrpb::cli {

// The exit status of bad arguments or bad input (an mrpb::Error), for every subcommand.
inline constexpr int kBadInputStatus = 2;

void addPluginsCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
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
void addReproduceCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addSlurmCommand(CLI::App& app);

// The options of `mrpb suite` and of `mrpb sweep`, registered on `cmd` (also by `mrpb slurm`,
// which passes them on to its tasks). The function returned builds the suite they say once the
// command line is parsed, one per --latency value, throwing mrpb::Error on bad input.
using SuiteOfOptions = std::function<std::vector<SuiteDef>()>;
SuiteOfOptions addSuiteOptions(CLI::App& cmd);
SuiteOfOptions addSweepOptions(CLI::App& cmd);

// The viewer page of a database's episode (`mrpb view DB --episode KEY`, docs/viewer.md), also
// written by `mrpb report --viewers`: from the frames `mrpb suite --frames` kept, else from the
// episode run again in a worker bounded by `limits` (saying so on stderr). Returns where the
// frames came from: "stored frames", "run again", or "run again, trajectory differs from the
// database's". Throws mrpb::Error naming the database and the key; writes nothing then.
std::string writeStoredEpisodeViewer(const std::filesystem::path& db, const std::string& key,
                                     const std::filesystem::path& page, const SandboxDef& limits);

// What `mrpb report` writes, for the commands that end in a report.
struct ReportDef {
  std::string db, out;
  bool plots = true;
  std::string objectives = "success,T,p_o,C";  // of a sweep's Pareto front
  std::string bench_json;                      // Google Benchmark JSON of param_scaling
  std::string viewers = "failed";  // which episodes get a viewer page: all, failed, none
  // At most this many pages (0: no cap), taken in turn from each planner configuration.
  int max_viewers = 100;
  SandboxDef limits;  // of the episodes run again for their pages
};
void writeReport(const ReportDef& def);

}  // namespace mrpb::cli
