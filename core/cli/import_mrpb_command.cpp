// `mrpb import-mrpb DIR --out OUT`: the MRPB 1.0 repository's scenarios as scenario files.
#include <iostream>

#include "commands.hpp"
#include "mrpb/error.hpp"
#include "mrpb/scenario_import.hpp"

namespace mrpb::cli {

void addImportMrpbCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import-mrpb", "Write scenario files for the 12 MRPB 1.0 scenarios of an MRPB checkout");
  struct Options {
    std::string dir;
    std::string out;
    MrpbImportDef def;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("dir", opt->dir, "MRPB repository (or data) folder with maps/, map10cm/, worlds/")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", opt->out, "Folder for the scenario files")->required();
  cmd->add_option("--pedestrian-radius", opt->def.pedestrian_radius,
                  "Disc radius of a walking person (m)")
      ->capture_default_str();
  cmd->add_option("--laser-height", opt->def.laser_height,
                  "Height that cuts the worlds' shapes (m)")
      ->capture_default_str();
  cmd->add_flag("--world-geometry", opt->def.world_geometry,
                "Add the worlds' boxes and cylinders to the 5 cm truth maps");
  cmd->callback([opt] {
    const MrpbImportResult r = importMrpb(opt->dir, opt->out, opt->def);
    for (const std::string& line : r.log) std::cout << line << "\n";
    std::cout << "wrote " << r.scenario_files.size() << " scenario files to " << opt->out << "\n";
  });
}

}  // namespace mrpb::cli
