// Loading planner plugins: dlopen, ABI checks, the declared parameters, and a registry of every
// planner found on the search path.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/planner.h"

namespace mrpb {

class PluginLibrary;  // one dlopen'ed shared object

// One declared parameter, copied out of the plugin's static schema.
struct ParamInfo {
  std::string key;
  mrpb_param_kind kind = MRPB_PARAM_DOUBLE;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  std::string unit;
  std::string help;
  std::vector<std::string> choices;

  std::string defaultText() const;  // the default as `--param` would spell it
};

// A planner type offered by a loaded library. Keeps its library loaded while it lives.
class PlannerType {
 public:
  PlannerType(std::shared_ptr<PluginLibrary> library, const mrpb_planner_descriptor* descriptor);

  const std::string& id() const { return id_; }
  std::string name() const;
  std::string version() const;
  std::string summary() const;
  const std::filesystem::path& libraryPath() const;
  const std::vector<ParamInfo>& params() const { return params_; }
  const ParamInfo* findParam(std::string_view key) const;
  const mrpb_planner_descriptor& descriptor() const { return *descriptor_; }

 private:
  std::shared_ptr<PluginLibrary> library_;
  const mrpb_planner_descriptor* descriptor_;
  std::string id_;
  std::vector<ParamInfo> params_;
};

// Converts a textual value ("0.3", "true", "RRTConnect") to the typed value the parameter
// declares, checking type and range. Throws mrpb::Error naming the key and what was expected;
// an unknown key gets the closest declared name as a suggestion.
mrpb_param_value parseParamValue(const PlannerType& type, std::string_view key,
                                 std::string_view text, std::string& choice_storage);

// Every planner found in the plugin search path, by id.
class PluginRegistry {
 public:
  // MRPB_PLUGIN_PATH (colon-separated), then, for an installed mrpb, <prefix>/lib/mrpb/plugins
  // beside its bin/; otherwise the build tree's plugins/, then the configured install prefix's.
  static std::vector<std::filesystem::path> defaultSearchPath();

  // Loads one library and registers its planners. Throws mrpb::Error when the file is missing,
  // is not a plugin (no entry symbol), was built for another ABI major, declares a descriptor
  // smaller than ABI 1.0's, or offers a planner id already registered.
  void loadFile(const std::filesystem::path& file);

  // Loads every lib*.so in the directories. Libraries that fail are skipped; their errors are
  // kept in problems() so a stale plugin cannot hide the good ones.
  void loadDirectories(const std::vector<std::filesystem::path>& dirs);

  const std::vector<std::shared_ptr<PlannerType>>& planners() const { return planners_; }
  const std::vector<std::string>& problems() const { return problems_; }

  // The planner with this id; throws mrpb::Error listing the known ids when absent.
  std::shared_ptr<PlannerType> get(std::string_view id) const;

 private:
  std::vector<std::shared_ptr<PlannerType>> planners_;
  std::vector<std::string> problems_;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closestName(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace mrpb
