// `mrpb scenarios [SPEC]`: lists scenarios and their tests.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "mrpb/error.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb::cli {
namespace {

std::vector<std::filesystem::path> resolveList(const std::string& list) {
  std::vector<std::filesystem::path> files;
  std::istringstream in(list);
  for (std::string spec; std::getline(in, spec, ',');) {
    for (auto& f : resolveScenarios(spec, builtinScenarioDir())) files.push_back(f);
  }
  return files;
}

void printScenario(const Scenario& s, bool verbose) {
  std::printf("%-34s %-18s %2zu tests  %zu people  truth %dx%d @ %.2f m  %s\n", s.name.c_str(),
              std::string(toString(s.family)).c_str(), s.tests.size(), s.pedestrians.size(),
              s.truth.info.width, s.truth.info.height, s.truth.info.resolution,
              s.description.c_str());
  if (!verbose) return;
  for (const ScenarioTest& t : s.tests) {
    std::printf("    %-10s start (%8.3f, %8.3f, %6.3f)  goal (%8.3f, %8.3f, %6.3f)  %.1f m apart\n",
                t.name.c_str(), t.start.x, t.start.y, t.start.theta, t.goal.x, t.goal.y,
                t.goal.theta, distance(t.start, t.goal));
  }
  std::printf("    file %s\n", s.file.string().c_str());
}

}  // namespace

void addScenariosCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("scenarios", "List scenarios and their tests");
  auto spec = std::make_shared<std::string>("builtin");
  auto brief = std::make_shared<bool>(false);
  cmd->add_option("spec", *spec, "builtin | NAME | FILE | DIR, or a comma-separated list of those")
      ->capture_default_str();
  cmd->add_flag("--brief", *brief, "One line per scenario, without its tests");
  cmd->callback([spec, brief] {
    for (const auto& file : resolveList(*spec)) printScenario(loadScenario(file), !*brief);
  });
}

}  // namespace mrpb::cli
