// `mrpb presets [NAME|FILE]`: the built-in presets, or one preset's every setting.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "mrpb/preset.hpp"

namespace mrpb::cli {

void addPresetsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("presets", "List the presets, or show one preset's settings");
  auto spec = std::make_shared<std::string>();
  cmd->add_option("preset", *spec, "A preset name or file: print every setting it makes");
  cmd->callback([spec] {
    if (spec->empty()) {
      for (const std::string& name : builtinPresetNames()) {
        const Preset p = loadPreset(name);
        std::printf("%-12s %s%s\n", name.c_str(), p.description.c_str(),
                    name == kDefaultPreset ? "  (default)" : "");
      }
      std::printf("folder: %s\n", builtinPresetDir().string().c_str());
      return;
    }
    const Preset p = loadPreset(*spec);
    std::printf("%s\n", nlohmann::json::parse(p.canonicalJson()).dump(2).c_str());
  });
}

}  // namespace mrpb::cli
