#include "mrpb/episode_scene.hpp"

#include "mrpb/error.hpp"

namespace mrpb {
namespace {

std::shared_ptr<const std::vector<CellRect>> mergedObstacles(const OccupancyGrid& truth) {
  if (truth.data.size() != truth.info.size())
    throw Error("episode scene: grid data size is not width * height");
  return std::make_shared<const std::vector<CellRect>>(mergeObstacleCells(truth));
}

}  // namespace

EpisodeScene::EpisodeScene(const OccupancyGrid& truth)
    : truth_(truth),
      obstacles_(mergedObstacles(truth_)),
      field_(truth_),
      surface_(truth_, *obstacles_),
      laser_grid_(std::make_shared<const LaserGrid>(truth_)) {}

bool EpisodeScene::builtFrom(const OccupancyGrid& truth) const {
  const GridInfo& a = truth_.info;
  const GridInfo& b = truth.info;
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y && truth_.data == truth.data;
}

}  // namespace mrpb
