// `mrpb export-ompl`: a results database as OMPL benchmark logs, one file per scenario, for
// ompl_benchmark_statistics and Planner Arena (docs/ompl-export.md).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "mrpb/ompl_export.hpp"

namespace mrpb::cli {

void addExportOmplCommand(CLI::App& app) {
  auto db = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto def = std::make_shared<OmplExportDef>();
  auto* cmd = app.add_subcommand(
      "export-ompl",
      "Write a results database as OMPL benchmark logs (one <scenario>.log per scenario)");
  cmd->add_option("db", *db, "Results database")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Folder for the .log files (created if needed)")->required();
  cmd->add_option("--suite", def->suite, "Only the episodes of this suite (mrpb suite --name)");
  cmd->callback([db, out, def] {
    for (const auto& file : exportOmpl(*db, *out, *def)) std::printf("%s\n", file.c_str());
    std::printf("read them with: ompl_benchmark_statistics %s/*.log -d benchmark.db\n",
                out->c_str());
  });
}

}  // namespace mrpb::cli
