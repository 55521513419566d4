// The simulated planar laser: exact ray casts against the ground-truth grid's obstacle cells
// (isObstacleCell) and the pedestrians' discs.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <vector>

#include "mrpb/grid.hpp"
#include "mrpb/huge_page_allocator.hpp"
#include "mrpb/laser_scan.hpp"
#include "mrpb/world.hpp"

namespace mrpb {

// Defaults: the paper's sensor (Hokuyo-like, 270 deg at 0.25 deg, 0.1 .. 30 m).
struct LaserDef {
  int beam_count = 1081;
  double angle_min = -0.75 * std::numbers::pi;  // rad, first beam, relative to the pose
  double angle_max = 0.75 * std::numbers::pi;   // rad, last beam
  double range_min = 0.1;   // m: returns closer than this are reported as -infinity (REP 117)
  double range_max = 30.0;  // m: no return within this is +infinity
  // Zero-mean Gaussian noise added to each return (m, standard deviation); 0 = exact.
  double noise_stddev = 0.0;
  std::uint64_t noise_seed = 0;
};

// What a laser needs of a truth grid, whatever its beams: the grid's geometry and, per quadrant
// (bit 0: toward -x, bit 1: toward -y), per cell, the side (cells, saturated at 255) of the
// largest obstacle-free square with that cell as its corner, so that a ray can cross it in one
// step. Immutable, so the lasers of every episode on one map may share one.
class LaserGrid {
 public:
  // Throws mrpb::Error on a grid whose resolution is not > 0 or whose data is not width x height.
  explicit LaserGrid(const OccupancyGrid& truth);

  const GridInfo& info() const { return info_; }
  const std::uint8_t* freeSquares(int quadrant) const {
    return free_squares_.data() + static_cast<std::size_t>(quadrant) * info_.size();
  }

 private:
  GridInfo info_;
  // The four quadrants' tables one after the other. Built once per truth map and read by every
  // worker a suite forks.
  std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> free_squares_;
};

class Laser {
 public:
  // Throws mrpb::Error on an invalid definition or grid.
  Laser(const LaserDef& def, const OccupancyGrid& truth);
  // Casts against `grid`, shared (not null). Throws mrpb::Error on an invalid definition.
  Laser(const LaserDef& def, std::shared_ptr<const LaserGrid> grid);

  // One scan from `sensor` (map frame). A range is the distance to the entry point of the first
  // obstacle cell or pedestrian disc along the beam. With noise on, each call draws fresh noise
  // from the laser's generator, so a Laser must not be shared between threads then.
  void scan(const Pose2& sensor, std::span<const PedestrianState> pedestrians,
            LaserScan& out) const;

  const LaserDef& def() const { return def_; }

 private:
  void castPedestrian(const Pose2& sensor, const PedestrianState& p,
                      std::vector<float>& ranges) const;

  LaserDef def_;
  double angle_increment_ = 0.0;
  std::shared_ptr<const LaserGrid> grid_;
  std::vector<double> beam_cos_;
  std::vector<double> beam_sin_;
  mutable std::mt19937_64 noise_rng_;
};

}  // namespace mrpb
