#include "mrpb/episode_scene.hpp"

namespace mrpb {

EpisodeScene::EpisodeScene(const OccupancyGrid& truth)
    : truth_(truth),
      field_(truth_),
      surface_(truth_),
      laser_grid_(std::make_shared<const LaserGrid>(truth_)) {}

bool EpisodeScene::builtFrom(const OccupancyGrid& truth) const {
  const GridInfo& a = truth_.info;
  const GridInfo& b = truth.info;
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin_x == b.origin_x && a.origin_y == b.origin_y && truth_.data == truth.data;
}

}  // namespace mrpb
