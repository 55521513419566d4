// `mrpb plugins`: every planner on the search path, with its parameters.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mrpb/plugin_catalog.hpp"
#include "mrpb/plugin_loader.hpp"

namespace mrpb::cli {

namespace {

const char* kindName(mrpb_param_kind k) {
  switch (k) {
    case MRPB_PARAM_BOOL:
      return "bool";
    case MRPB_PARAM_INT:
      return "int";
    case MRPB_PARAM_DOUBLE:
      return "double";
    case MRPB_PARAM_CHOICE:
      return "choice";
  }
  return "?";
}

std::string rangeOf(const ParamInfo& p) {
  if (p.kind == MRPB_PARAM_CHOICE) {
    std::string s;
    for (const auto& c : p.choices) s += (s.empty() ? "" : "|") + c;
    return s;
  }
  if (p.kind == MRPB_PARAM_BOOL) return "true|false";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "[%g, %g]", p.min_value, p.max_value);
  return buf;
}

std::string featureList(const PlannerInfo& t) {
  std::string s;
  for (const auto& f : t.features) s += (s.empty() ? "" : ", ") + f;
  return s.empty() ? "(none declared)" : s;
}

void printPlanner(const PlannerInfo& t, bool verbose) {
  std::printf("%s  %s  v%s\n  %s\n  features: %s\n  from %s\n", t.id.c_str(), t.name.c_str(),
              t.version.c_str(), t.summary.c_str(), featureList(t).c_str(), t.library.c_str());
  if (!verbose) return;
  std::printf("  sha256 %s\n", t.library_sha256.c_str());
  for (const ParamInfo& p : t.params) {
    std::printf("    %-36s %-6s default %-10s %-18s %-6s %s\n", p.key.c_str(), kindName(p.kind),
                p.defaultText().c_str(), rangeOf(p).c_str(), p.unit.c_str(), p.help.c_str());
  }
}

}  // namespace

void addPluginsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plugins", "List the planners on the plugin search path with their parameters");
  auto plugin_files = std::make_shared<std::vector<std::string>>();
  auto brief = std::make_shared<bool>(false);
  cmd->add_option("--plugin", *plugin_files, "Also load this plugin file")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--brief", *brief, "Planners only, without their parameters");
  cmd->callback([plugin_files, brief] {
    const std::vector<std::filesystem::path> named(plugin_files->begin(), plugin_files->end());
    const PluginCatalog catalog =
        PluginCatalog::discover(named, PluginRegistry::defaultSearchPath());
    for (const auto& t : catalog.planners()) printPlanner(t, !*brief);
    for (const auto& p : catalog.problems()) std::fprintf(stderr, "skipped: %s\n", p.c_str());
    if (catalog.planners().empty())
      std::fprintf(stderr, "no planners found; set MRPB_PLUGIN_PATH to a folder of plugins\n");
  });
}

}  // namespace mrpb::cli
