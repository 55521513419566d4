// What the host knows of the planners it can run, learned without running any plugin code in
// its own process: each library is loaded in a sandbox of its own, which reports what the
// library declares, so that a library that crashes, hangs or never stops listing planners is
// reported as a problem and the others stay usable.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrpb/plugin_loader.hpp"
#include "mrpb/sandbox.hpp"

namespace mrpb {

class PluginCatalog {
 public:
  // Describes the planners of `named_files` (given with --plugin) and of every lib*.so in
  // `search_dirs`. A named file that cannot be loaded throws mrpb::Error; a library of the
  // search path that cannot is skipped and kept in problems().
  static PluginCatalog discover(const std::vector<std::filesystem::path>& named_files,
                                const std::vector<std::filesystem::path>& search_dirs);

  // Every planner found, named libraries first; an id may appear twice (see get).
  const std::vector<PlannerInfo>& planners() const { return planners_; }
  const std::vector<std::string>& problems() const { return problems_; }

  // The planner with this id. A named library's planner is taken over the search path's (and
  // `note`, when given, says which it replaced); two libraries of the search path offering it,
  // or two named ones, throw mrpb::Error naming both; an unknown id throws with the known ones.
  const PlannerInfo& get(std::string_view id, std::string* note = nullptr) const;

 private:
  std::vector<PlannerInfo> planners_;
  std::vector<bool> named_;  // per planner: from a --plugin file
  std::vector<std::string> problems_;
};

// The limits of the sandbox that loads one library to describe it.
SandboxDef catalogSandbox();

// The SHA-256 of a file's bytes as 64 hex digits. Throws mrpb::Error if it cannot be read.
std::string fileSha256(const std::filesystem::path& file);
// The SHA-256 of `bytes` as 64 hex digits.
std::string sha256Hex(std::string_view bytes);

// PlannerInfo lists as JSON, the catalog's report from its sandboxes. The decoder checks every
// field, bounds every string and list, and throws mrpb::Error on anything else.
std::string encodePlannerInfos(const std::vector<PlannerInfo>& infos);
std::vector<PlannerInfo> decodePlannerInfos(std::string_view text);

}  // namespace mrpb
