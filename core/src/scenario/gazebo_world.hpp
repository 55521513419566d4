// Reading a Gazebo SDF world: the static collision shapes cut by a horizontal plane (the laser's
// scan plane) and the <actor> scripts as pedestrians.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"
#include "mrpb/pedestrian.hpp"

namespace mrpb::scenario {

// A box's cross-section: a rectangle of size_x by size_y centred at pose (yaw = pose.theta).
struct WorldRectangle {
  std::string name;  // model/link/collision
  Pose2 pose;
  double size_x = 0.0;
  double size_y = 0.0;
};

// A vertical cylinder's cross-section.
struct WorldDisc {
  std::string name;
  Vec2 centre;
  double radius = 0.0;
};

struct GazeboWorld {
  std::vector<WorldRectangle> rectangles;
  std::vector<WorldDisc> discs;
  std::vector<std::string> meshes;       // mesh collisions cut by the plane: not used as geometry
  int shapes_off_plane = 0;              // boxes/cylinders entirely above or below the plane
  std::vector<std::string> unsupported;  // tilted shapes and other geometry kinds (planes excluded)
  std::vector<Pedestrian> actors;        // in document order
  std::vector<std::string> warnings;     // tolerated oddities (e.g. a pose with 7 numbers)
};

// Parses `file`; shapes are cut at `plane_height` (m). Actors become discs of `actor_radius`.
// The <state> block, if any, gives the models' and links' world poses, as Gazebo applies it at
// load. Throws mrpb::Error on unreadable XML or malformed numbers.
GazeboWorld readGazeboWorld(const std::filesystem::path& file, double plane_height,
                            double actor_radius);

// The bounding box of every shape, grown by margin (m), as a grid of the given resolution.
GridInfo boundsOf(const GazeboWorld& world, double resolution, double margin);

// Marks every cell whose centre lies inside a shape as occupied.
void rasterize(const GazeboWorld& world, OccupancyGrid& grid);

}  // namespace mrpb::scenario
