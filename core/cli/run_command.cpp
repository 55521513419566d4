// `mrpb run`: one episode of one planner, printed as a metrics table and written to a folder.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "episode_options.hpp"
#include "mrpb/machine_info.hpp"

namespace mrpb::cli {

namespace {

// The planner id comes from a plugin: only its plain characters go into the folder name.
std::string fileNamePart(std::string text) {
  for (char& c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return text.substr(0, 64);
}

std::filesystem::path defaultOutDir(const std::string& planner) {
  std::string stamp = timestampNow().substr(0, 19);
  for (char& c : stamp)
    if (c == ':') c = '-';
  for (int i = 1;; ++i) {
    std::filesystem::path dir = std::filesystem::path("runs") /
                                (stamp + "-" + fileNamePart(planner) + "-" + std::to_string(i));
    if (!std::filesystem::exists(dir)) return dir;
  }
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto o = std::make_shared<EpisodeOptions>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("run", "Run one closed-loop episode and report the MRPB metrics");
  addEpisodeOptions(*cmd, *o);
  cmd->add_option("--out", *out, "Output folder (default: a new folder under ./runs)");
  cmd->callback([o, out] {
    auto e = prepareEpisode(*o);
    const std::filesystem::path dir =
        out->empty() ? defaultOutDir(e->info.planner_id) : std::filesystem::path(*out);
    std::filesystem::create_directories(dir);  // an unusable --out fails before the episode runs
    const EpisodeResult result = runEpisode(e->def, *e->planner);
    writeRunOutput(dir, result, e->info);
    std::printf("%s", metricsTable(result).c_str());
    std::printf("output: %s\n", dir.c_str());
  });
}

}  // namespace mrpb::cli
