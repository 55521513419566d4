// `mrpb record`: runs one episode and writes every observation the planner saw, for the
// per-call benchmarks to replay.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "episode_options.hpp"
#include "mrpb/planner_bench.hpp"

namespace mrpb::cli {

void addRecordCommand(CLI::App& app) {
  auto o = std::make_shared<EpisodeOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "record", "Record the observations of one episode for the per-call benchmarks");
  addEpisodeOptions(*cmd, *o);
  cmd->add_option("--out", *out, "Observation log file to write")->required();
  cmd->callback([o, out] {
    auto e = prepareEpisode(*o);
    EpisodeResult result;
    const ObservationLog log = recordObservations(e->def, *createPlanner(*e), &result);
    log.save(*out);
    std::printf("%zu observations (episode: %s) -> %s\n", log.size(),
                std::string(outcomeName(result.outcome)).c_str(), out->c_str());
  });
}

}  // namespace mrpb::cli
