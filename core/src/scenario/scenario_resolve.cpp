// Turning a scenario spec ("builtin", NAME, FILE or DIR) into scenario files.
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "../common/install_layout.hpp"
#include "mrpb/error.hpp"
#include "mrpb/scenario.hpp"

namespace mrpb {
namespace {

namespace fs = std::filesystem;

// Scenario files are YAML maps with a `tests` key; this tells them from ROS map.yaml files
// that may share the folder.
bool isScenarioFile(const fs::path& p) {
  if (p.extension() != ".yaml" && p.extension() != ".yml") return false;
  try {
    const YAML::Node root = YAML::LoadFile(p.string());
    return root.IsMap() && root["tests"].IsDefined();
  } catch (const YAML::Exception&) {
    return true;  // let loadScenario report what is wrong with it
  }
}

std::vector<fs::path> scenarioFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && isScenarioFile(e.path())) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Folders searched for a scenario NAME after the built-in one: MRPB_SCENARIOS, colon-separated
// (e.g. the output folder of `mrpb import-mrpb`).
std::vector<fs::path> searchDirs(const fs::path& builtin_dir) {
  std::vector<fs::path> dirs{builtin_dir};
  if (const char* env = std::getenv("MRPB_SCENARIOS")) {
    std::istringstream in(env);
    for (std::string d; std::getline(in, d, ':');) {
      if (!d.empty()) dirs.emplace_back(d);
    }
  }
  return dirs;
}

}  // namespace

fs::path builtinScenarioDir() {
  if (const char* env = std::getenv("MRPB_BUILTIN_SCENARIOS"); env != nullptr && *env != '\0') {
    return env;
  }
  if (fs::path installed = installedDir(MRPB_INSTALL_SCENARIOS_DIR); !installed.empty()) {
    return installed;
  }
  if (fs::is_directory(MRPB_INSTALL_SCENARIOS_DIR)) return MRPB_INSTALL_SCENARIOS_DIR;
  return MRPB_SOURCE_SCENARIOS_DIR;
}

std::vector<fs::path> resolveScenarios(std::string_view spec, const fs::path& builtin_dir) {
  const std::string s(spec);
  if (s == "builtin") {
    if (!fs::is_directory(builtin_dir)) {
      throw Error("built-in scenarios: folder " + builtin_dir.string() + " not found");
    }
    return scenarioFilesIn(builtin_dir);
  }
  if (fs::is_directory(s)) {
    std::vector<fs::path> files = scenarioFilesIn(s);
    if (files.empty()) throw Error(s + ": no scenario files (*.yaml with tests) in this folder");
    return files;
  }
  if (fs::is_regular_file(s)) return {fs::path(s)};
  std::string searched;
  for (const fs::path& dir : searchDirs(builtin_dir)) {
    for (const char* ext : {".yaml", ".yml"}) {
      const fs::path candidate = dir / (s + ext);
      if (fs::is_regular_file(candidate)) return {candidate};
    }
    searched += " " + dir.string();
  }
  throw Error("scenario '" + s +
              "': expected 'builtin', a scenario file, a folder, or a name "
              "found in:" +
              searched + " (set MRPB_SCENARIOS to add folders)");
}

}  // namespace mrpb
