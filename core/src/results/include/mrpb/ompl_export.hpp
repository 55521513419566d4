// Export of a results database to OMPL's benchmark log format (what ompl::tools::Benchmark
// writes and ompl_benchmark_statistics reads into the SQLite that Planner Arena shows).
// The format holds one experiment per file, so each scenario becomes one file
// <out_dir>/<scenario>.log: one "planner" per planner + parameter set, one run per episode,
// the episode's metrics as run properties and its per-call d, c, v as progress properties.
// Field by field: docs/ompl-export.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mrpb {

struct OmplExportDef {
  std::string suite;  // only the episodes of this suite (`mrpb suite --name`); empty: all
};

// Writes one log per scenario of the database into out_dir (created if needed), in scenario
// order, and returns the files. The output depends only on the database. Throws mrpb::Error
// naming the file when it is not a results database or holds no matching episode.
std::vector<std::filesystem::path> exportOmpl(const std::filesystem::path& db,
                                              const std::filesystem::path& out_dir,
                                              const OmplExportDef& def = {});

}  // namespace mrpb
