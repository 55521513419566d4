// Importing the MRPB 1.0 repository's scenarios (maps, config.txt tests, Gazebo worlds) as
// scenario files. The written files refer to the MRPB map files where they are; nothing of
// the MRPB data is copied.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mrpb {

struct MrpbImportDef {
  double pedestrian_radius = 0.25;  // m; disc of a Gazebo <actor> (a walking adult's shoulders)
  double laser_height = 0.2;        // m; the plane that cuts the worlds' collision shapes
  // Adds the worlds' boxes and cylinders to the 5 cm truth maps (union). Off: the maps alone
  // are the truth, as in the MRPB repository.
  bool world_geometry = false;
};

struct MrpbImportResult {
  std::vector<std::filesystem::path> scenario_files;  // one per MRPB scenario, in table order
  std::vector<std::string> log;  // per scenario: tests, pedestrians, world shapes and meshes
};

// Reads the MRPB layout under mrpb_dir (maps/, map10cm/, worlds/) and writes one scenario file
// per MRPB scenario into out_dir (created if needed), plus the generated open-space map of
// six_people under out_dir/maps/. Each written file is loaded back as a check. Throws
// mrpb::Error naming the file and line of malformed input.
MrpbImportResult importMrpb(const std::filesystem::path& mrpb_dir,
                            const std::filesystem::path& out_dir, const MrpbImportDef& def = {});

}  // namespace mrpb
