// The master grid and the update cycle of costmap_2d's LayeredCostmap: recentre a rolling
// window, collect the layers' bounds, reset that box, then static, obstacle and inflation.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "costmap_footprint.hpp"
#include "costmap_inflation_layer.hpp"
#include "costmap_obstacle_layer.hpp"
#include "costmap_static_layer.hpp"
#include "costmap_window.hpp"
#include "mrpb/costmap.hpp"
#include "mrpb/error.hpp"
#include "mrpb/plugin/footprint.hpp"

namespace mrpb {

using costmap::WorldBounds;

struct LayeredCostmap::Layers {
  std::optional<costmap::StaticLayer> static_layer;
  std::optional<costmap::ObstacleLayer> obstacle_layer;
  std::optional<costmap::InflationLayer> inflation_layer;
};

CostmapDef CostmapDef::local() {
  CostmapDef def;
  def.rolling_window = true;
  def.width = 5.5;
  def.height = 5.5;
  def.resolution = 0.05;
  def.inflation_layer = false;
  return def;
}

CostmapDef CostmapDef::global() {
  CostmapDef def;
  def.rolling_window = false;
  def.clearing = Clearing::kThroughHit;
  return def;
}

namespace {

void require(bool ok, const char* field, const std::string& expected, double got) {
  if (!ok) {
    throw Error(std::string("CostmapDef.") + field + ": expected " + expected + ", got " +
                std::to_string(got));
  }
}

void validate(const CostmapDef& def, const OccupancyGrid* map) {
  require(def.resolution > 0.0 && std::isfinite(def.resolution), "resolution", "> 0",
          def.resolution);
  if (def.rolling_window) {
    require(def.width >= def.resolution, "width", ">= resolution", def.width);
    require(def.height >= def.resolution, "height", ">= resolution", def.height);
  }
  require(def.lethal_threshold >= 1 && def.lethal_threshold <= 100, "lethal_threshold", "1..100",
          def.lethal_threshold);
  require(def.obstacle_range >= 0.0, "obstacle_range", ">= 0", def.obstacle_range);
  require(def.raytrace_range >= 0.0, "raytrace_range", ">= 0", def.raytrace_range);
  require(def.through_hit_beyond >= 0.0, "through_hit_beyond", ">= 0", def.through_hit_beyond);
  if (def.rolling_window && def.clearing == CostmapDef::Clearing::kThroughHit)
    throw Error("CostmapDef.clearing: kThroughHit needs a fixed costmap, not a rolling window");
  require(def.robot_radius > 0.0, "robot_radius", "> 0", def.robot_radius);
  require(def.footprint_padding >= 0.0, "footprint_padding", ">= 0", def.footprint_padding);
  require(def.inflation_radius >= 0.0, "inflation_radius", ">= 0", def.inflation_radius);
  require(def.cost_scaling_factor >= 0.0, "cost_scaling_factor", ">= 0", def.cost_scaling_factor);
  if (map == nullptr && (def.static_layer || !def.rolling_window)) {
    throw Error(
        "LayeredCostmap: a static map is required by the static layer and by a costmap that "
        "is not a rolling window");
  }
  if (map != nullptr && (map->info.width <= 0 || map->info.height <= 0 ||
                         !(map->info.resolution > 0.0) || map->data.size() != map->info.size())) {
    throw Error("LayeredCostmap: static map: expected positive size and resolution and " +
                std::to_string(map->info.size()) + " cells, got " +
                std::to_string(map->data.size()));
  }
}

// Cells of a length: costmap_2d truncates; the small slack keeps 5.5 / 0.05 at 110.
int cellsOf(double length, double resolution) {
  return static_cast<int>(length / resolution + 1e-9);
}

GridInfo masterGeometry(const CostmapDef& def, const OccupancyGrid* map) {
  GridInfo info;
  info.resolution = def.resolution;
  if (def.rolling_window) {
    // Anchored at the world origin until the first update recentres it, as costmap_2d does.
    info.width = cellsOf(def.width, def.resolution);
    info.height = cellsOf(def.height, def.resolution);
    return info;
  }
  info.width = std::max(1, static_cast<int>(std::lround(map->info.sizeX() / def.resolution)));
  info.height = std::max(1, static_cast<int>(std::lround(map->info.sizeY() / def.resolution)));
  info.origin_x = map->info.origin_x;
  info.origin_y = map->info.origin_y;
  return info;
}

// Where the static layer leaves the master grid unknown (all of it without a static layer):
// there only the obstacle layer can hold a wall.
std::vector<std::uint8_t> cellsUnknownInPrior(const costmap::StaticLayer* static_layer,
                                              const GridInfo& master) {
  CostGrid prior(master, kCostUnknown);
  if (static_layer != nullptr)
    static_layer->updateCosts(prior, {0, 0, master.width, master.height});
  std::vector<std::uint8_t> unknown(prior.data.size());
  std::transform(prior.data.begin(), prior.data.end(), unknown.begin(),
                 [](std::uint8_t c) { return c == kCostUnknown ? 1 : 0; });
  return unknown;
}

}  // namespace

LayeredCostmap::LayeredCostmap(const CostmapDef& def, const OccupancyGrid* static_map)
    : def_(def), layers_(std::make_unique<Layers>()) {
  validate(def, static_map);
  master_ =
      CostGrid(masterGeometry(def, static_map), def.track_unknown_space ? kCostUnknown : kCostFree);
  const costmap::Polygon footprint =
      plugin::paddedCircleFootprint<Vec2>(def.robot_radius, def.footprint_padding);
  inscribed_radius_ = costmap::inscribedRadius(footprint);
  if (def.static_layer) layers_->static_layer.emplace(def, *static_map);
  if (def.obstacle_layer) {
    layers_->obstacle_layer.emplace(def, master_.info, footprint);
    if (def.clearing == CostmapDef::Clearing::kThroughHit)
      layers_->obstacle_layer->rememberHitsIn(cellsUnknownInPrior(
          layers_->static_layer ? &*layers_->static_layer : nullptr, master_.info));
  }
  if (def.inflation_layer) layers_->inflation_layer.emplace(def, inscribed_radius_);
}

LayeredCostmap::~LayeredCostmap() = default;
LayeredCostmap::LayeredCostmap(LayeredCostmap&&) noexcept = default;
LayeredCostmap& LayeredCostmap::operator=(LayeredCostmap&&) noexcept = default;

void LayeredCostmap::clearObstaclesOutside(const Pose2& robot, double side) {
  if (!layers_->obstacle_layer) return;
  layers_->obstacle_layer->clearOutside(robot, side);
  full_update_ = true;
}

void LayeredCostmap::update(const Pose2& robot, const LaserScan* scan) {
  const std::uint8_t unknown = def_.track_unknown_space ? kCostUnknown : kCostFree;
  if (def_.rolling_window) {
    costmap::scrollTo(master_, robot.x - costmap::rollingSizeX(master_.info) / 2,
                      robot.y - costmap::rollingSizeY(master_.info) / 2, unknown);
  }
  Layers& l = *layers_;
  WorldBounds bounds;
  if (l.static_layer) l.static_layer->updateBounds(def_.rolling_window, bounds);
  if (l.obstacle_layer) l.obstacle_layer->updateBounds(robot, scan, bounds);
  if (l.inflation_layer) l.inflation_layer->updateBounds(bounds);
  if (full_update_) {
    bounds.touch(master_.info.origin_x, master_.info.origin_y);
    bounds.touch(master_.info.origin_x + master_.info.sizeX(),
                 master_.info.origin_y + master_.info.sizeY());
    full_update_ = false;
  }

  last_box_ = costmap::boundsToCells(master_.info, bounds);
  if (last_box_.empty()) return;
  costmap::fillBox(master_, last_box_, unknown);
  if (l.static_layer) l.static_layer->updateCosts(master_, last_box_);
  if (l.obstacle_layer) l.obstacle_layer->updateCosts(master_, last_box_);
  if (l.inflation_layer) l.inflation_layer->updateCosts(master_, last_box_);
}

}  // namespace mrpb
