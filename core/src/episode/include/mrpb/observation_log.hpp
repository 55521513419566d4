// Observations recorded from real episodes (`mrpb record`), replayed by the per-call
// benchmarks as Nav2's controller benchmarks do: reset, then set_global_path where the episode
// had a new plan, then plan() on each observation in order.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "mrpb/episode.hpp"
#include "mrpb/planner.h"

namespace mrpb {

class ObservationLog {
 public:
  explicit ObservationLog(const mrpb_robot& robot = mrpb_robot_default()) : robot_(robot) {}

  // Copies everything the call borrowed.
  void add(const CallView& call);
  std::size_t size() const { return records_.size(); }
  const mrpb_robot& robot() const { return robot_; }

  // A view of observation i, valid while this log lives and is not modified.
  mrpb_observation observation(std::size_t i) const;
  // The global path handed over right before observation i (empty if none was).
  std::span<const mrpb_pose2> newGlobalPath(std::size_t i) const;

  // A little-endian binary file ("MRPBOBS1"); written atomically. Throws mrpb::Error.
  void save(const std::filesystem::path& file) const;
  static ObservationLog load(const std::filesystem::path& file);

 private:
  struct Record {
    double time = 0.0;
    mrpb_pose2 pose{}, goal{};
    mrpb_twist2 velocity{};
    std::uint32_t map_width = 0, map_height = 0;
    double map_resolution = 0.0, map_origin_x = 0.0, map_origin_y = 0.0;
    std::vector<std::uint8_t> map;
    double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;
    mrpb_pose2 sensor_pose{};
    std::vector<float> ranges;
    std::vector<mrpb_pose2> path;
    std::vector<mrpb_pose2> new_path;
    std::vector<mrpb_moving_obstacle> moving;
  };
  mrpb_robot robot_;
  std::vector<Record> records_;
};

}  // namespace mrpb
