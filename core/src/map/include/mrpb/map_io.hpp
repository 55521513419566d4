// Occupancy maps in the ROS map_server format: a YAML metadata file naming a PGM image.
//
// Loading follows map_server (ROS 1) semantics. YAML fields: image (a path relative to the YAML's
// folder, or absolute), resolution (m/cell), origin [x, y, yaw] (m, m, rad: the world pose of the
// lower-left pixel), negate (0/1), occupied_thresh, free_thresh, mode (trinary (default) | scale |
// raw). Images are PGM, binary (P5) or plain (P2), any maxval 1..65535. Image row 0 is the top of
// the map (largest y). With p the pixel brightness scaled to 0..1 (1 - p when negate):
//   occ = 1 - p;  occ > occupied_thresh -> 100;  occ < free_thresh -> 0;
//   otherwise trinary -> -1, scale -> 1 + 98 (occ - free_thresh) / (occupied_thresh - free_thresh);
//   raw: the 8-bit pixel value itself (after negate), stored as int8 like map_server does
//   (so 255 reads as -1).
// mrpb grids are axis-aligned, so a non-zero origin yaw is rejected rather than ignored.
#pragma once

#include <filesystem>
#include <string>

#include "mrpb/grid.hpp"

namespace mrpb {

// Throws mrpb::Error naming the file and the problem (missing image, missing or bad field,
// bad PGM header, truncated pixel data, bad maxval).
OccupancyGrid loadMap(const std::filesystem::path& yaml);

// How saveMap turns occupancy values into pixels, as ROS map_saver: 0 <= value <= free_max ->
// 254 (free), value >= occupied_min -> 0 (occupied), anything else (unknown, in between) -> 205.
struct SaveMapDef {
  int occupied_min = 65;
  int free_max = 25;
  // Image file name written beside the YAML; empty: the YAML's stem + ".pgm".
  std::string image;
};

// Writes the PGM (P5) and the YAML (thresholds 0.65 / 0.196, negate 0, trinary), each atomically
// (temporary file, then rename). Values -1, 0 and 100 survive a round trip through loadMap.
void saveMap(const OccupancyGrid& map, const std::filesystem::path& yaml,
             const SaveMapDef& def = {});

}  // namespace mrpb
