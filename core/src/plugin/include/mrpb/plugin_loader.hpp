// Loading planner plugins: dlopen, ABI checks, the declared parameters, and a registry of every
// planner found on the search path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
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

// What a planner declares of itself, as plain data: what the host keeps of a plugin without
// keeping the plugin loaded (PluginCatalog), and what a loaded PlannerType copies out.
struct PlannerInfo {
  std::string id;  // [a-z0-9_]+
  std::string name, version, summary;
  std::filesystem::path library;  // absolute
  std::string library_sha256;     // of the library file's bytes; empty where not computed
  std::vector<ParamInfo> params;
  std::vector<std::string> features;  // descriptor.features, each [a-z0-9-]+, at most kMaxFeatures

  const ParamInfo* findParam(std::string_view key) const;
};

// A planner type offered by a loaded library. Keeps its library loaded while it lives.
class PlannerType {
 public:
  // Copies and checks what the descriptor declares; throws mrpb::Error naming the library, the
  // planner and the field that breaks planner.h's rules.
  PlannerType(std::shared_ptr<PluginLibrary> library, const mrpb_planner_descriptor* descriptor);

  const PlannerInfo& info() const { return info_; }
  const std::string& id() const { return info_.id; }
  const std::string& version() const { return info_.version; }
  const std::filesystem::path& libraryPath() const { return info_.library; }
  const std::vector<ParamInfo>& params() const { return info_.params; }
  const ParamInfo* findParam(std::string_view key) const { return info_.findParam(key); }
  const mrpb_planner_descriptor& descriptor() const { return *descriptor_; }

 private:
  std::shared_ptr<PluginLibrary> library_;
  const mrpb_planner_descriptor* descriptor_;
  PlannerInfo info_;
};

// Converts a textual value ("0.3", "true", "RRTConnect") to the typed value the parameter
// declares, checking type and range. Throws mrpb::Error naming the key and what was expected;
// an unknown key gets the closest declared name as a suggestion.
mrpb_param_value parseParamValue(const PlannerInfo& planner, std::string_view key,
                                 std::string_view text, std::string& choice_storage);

// The full parameter set of `planner` after `params` (key, value text) are applied over the
// defaults, each checked as parseParamValue does. Throws mrpb::Error.
std::map<std::string, std::string> resolveParamValues(
    const PlannerInfo& planner, const std::vector<std::pair<std::string, std::string>>& params);

// The most planners one library may offer, and the longest text the host copies out of a
// plugin (names, help, last_error, log lines); longer text is cut with a note.
inline constexpr std::uint32_t kMaxPlannersPerLibrary = 256;
inline constexpr std::size_t kMaxFeatures = 64;
inline constexpr std::size_t kMaxPluginText = 4096;
// A string a plugin hands over, read at most kMaxPluginText bytes far; NULL reads as "".
std::string pluginText(const char* text, std::size_t limit = kMaxPluginText);

// Every planner found in the plugin search path, by id.
class PluginRegistry {
 public:
  // MRPB_PLUGIN_PATH (colon-separated), then, for an installed mrpb, <prefix>/lib/mrpb/plugins
  // beside its bin/; otherwise the build tree's plugins/, then the configured install prefix's.
  static std::vector<std::filesystem::path> defaultSearchPath();

  // Loads one library in this process and registers its planners. Throws mrpb::Error when the
  // file is missing, is not a plugin (no entry symbol), was built for another ABI major,
  // declares a descriptor smaller than ABI 1.0's or breaking planner.h's rules, offers more than
  // kMaxPlannersPerLibrary planners, or offers a planner id already registered. A bare file
  // name is a file in the current folder, not a name for dlopen's library search.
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
