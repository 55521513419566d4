#include <gtest/gtest.h>

#include <vector>

#include "mrpb/ompl_local/local_path.hpp"

namespace mrpb::ompl_local {
namespace {

TEST(NearestIndex, LocalPathsAndGlobalPosesGiveTheSameIndex) {
  const std::vector<PathPoint> path = {{0, 0, 0, false}, {1, 0, 0, false}, {2, 1, 0, true}};
  const std::vector<mrpb_pose2> poses = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}};
  // (1.6, 0.6): squared distances 2.92, 0.52, 0.32 to the three points.
  EXPECT_EQ(nearestIndex(path, 1.6, 0.6), 2u);
  EXPECT_EQ(nearestIndex(poses, 1.6, 0.6), 2u);
  EXPECT_EQ(nearestIndex(path, 0.9, -0.3), 1u);
  EXPECT_EQ(nearestIndex(poses, 0.9, -0.3), 1u);
}

TEST(NearestIndex, TiesKeepTheFirstPointAndAnEmptyPathGivesZero) {
  const std::vector<mrpb_pose2> poses = {{0, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(nearestIndex(poses, 1.0, 0.0), 0u);
  EXPECT_EQ(nearestIndex(std::vector<mrpb_pose2>{}, 1.0, 0.0), 0u);
}

}  // namespace
}  // namespace mrpb::ompl_local
