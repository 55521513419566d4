#include "costmap_inflation_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpb::costmap {

std::uint8_t inflationCost(double distance_cells, double resolution, double inscribed_radius,
                           double cost_scaling_factor) {
  if (distance_cells == 0.0) return kCostLethal;
  const double d = distance_cells * resolution;
  if (d <= inscribed_radius) return kCostInscribed;
  const double factor = std::exp(-cost_scaling_factor * (d - inscribed_radius));
  return static_cast<std::uint8_t>((kCostInscribed - 1) * factor);
}

InflationLayer::InflationLayer(const CostmapDef& def, double inscribed_radius)
    : def_(def),
      cell_radius_(
          static_cast<int>(std::max(0.0, std::ceil(def.inflation_radius / def.resolution)))),
      table_size_(cell_radius_ + 2) {
  const auto n = static_cast<std::size_t>(table_size_ * table_size_);
  std::vector<double> distances(n);
  cost_table_.resize(n);
  for (int dx = 0; dx < table_size_; ++dx) {
    for (int dy = 0; dy < table_size_; ++dy) {
      const double d = std::hypot(static_cast<double>(dx), static_cast<double>(dy));
      distances[tableIndex(dx, dy)] = d;
      cost_table_[tableIndex(dx, dy)] =
          inflationCost(d, def.resolution, inscribed_radius, def.cost_scaling_factor);
    }
  }
  // One bin per distinct distance within the radius, as costmap_2d's map keyed by distance.
  std::vector<double> within;
  for (double d : distances) {
    if (d <= cell_radius_) within.push_back(d);
  }
  std::sort(within.begin(), within.end());
  within.erase(std::unique(within.begin(), within.end()), within.end());
  bin_table_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = std::lower_bound(within.begin(), within.end(), distances[i]);
    bin_table_[i] = distances[i] <= cell_radius_ ? static_cast<int>(it - within.begin()) : -1;
  }
  bins_.resize(within.size());
}

void InflationLayer::updateBounds(WorldBounds& bounds) {
  const WorldBounds previous = last_bounds_;
  last_bounds_ = bounds;
  if (first_update_) {
    first_update_ = false;
    constexpr double kHuge = std::numeric_limits<float>::max();
    bounds = {-kHuge, -kHuge, kHuge, kHuge};
    return;
  }
  const double r = def_.inflation_radius;
  bounds.min_x = std::min(previous.min_x, bounds.min_x) - r;
  bounds.min_y = std::min(previous.min_y, bounds.min_y) - r;
  bounds.max_x = std::max(previous.max_x, bounds.max_x) + r;
  bounds.max_y = std::max(previous.max_y, bounds.max_y) + r;
}

void InflationLayer::updateCosts(CostGrid& master, const CellBox& box) {
  if (cell_radius_ == 0 || box.empty()) return;
  const GridInfo& info = master.info;
  if (state_.size() != info.size()) state_.assign(info.size(), 0);
  const auto span = static_cast<std::uint32_t>(bins_.size() + 1);
  if (base_ > std::numeric_limits<std::uint32_t>::max() - 2 * span) {
    // Wrapping would let stale states alias this update's.
    std::fill(state_.begin(), state_.end(), 0);
    base_ = 0;
  }
  base_ += span;
  // Obstacles up to one radius outside the box reach into it.
  const int x0 = std::max(0, box.x0 - cell_radius_);
  const int y0 = std::max(0, box.y0 - cell_radius_);
  const int x1 = std::min(info.width, box.x1 + cell_radius_);
  const int y1 = std::min(info.height, box.y1 + cell_radius_);
  std::vector<Cell>& seeds = bins_.front();
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (master.data[info.index(x, y)] == kCostLethal) seeds.push_back({x, y, x, y});
    }
  }

  // Locals throughout: the queue's stores could otherwise alias every member and size read.
  std::uint8_t* costs = master.data.data();
  std::uint32_t* state = state_.data();
  const std::uint32_t base = base_;
  const std::uint8_t* cost_table = cost_table_.data();
  const int* bin_table = bin_table_.data();
  std::vector<Cell>* bins = bins_.data();
  const int table_size = table_size_;
  const int last_x = info.width - 1;
  const int last_y = info.height - 1;
  const auto w = static_cast<std::size_t>(info.width);
  // Queues an unexpanded cell in its distance bin if it lies within the radius of the source.
  // An entry in a bin already walked, or behind the cell's earliest entry (in a later bin, or
  // later in the same one), would find the cell expanded: such entries are not made. The
  // earliest entry of an unexpanded cell is never in a bin already walked.
  int walking = 0;
  const auto enqueue = [&](std::size_t index, int x, int y, int src_x, int src_y) {
    std::uint32_t& s = state[index];
    if (s == base) return;
    const int bin = bin_table[std::abs(x - src_x) * table_size + std::abs(y - src_y)];
    if (bin < walking) return;  // also beyond the radius (-1)
    const std::uint32_t queued = base + 1 + static_cast<std::uint32_t>(bin);
    if (s - base <= queued - base) return;
    s = queued;
    bins[bin].push_back({x, y, src_x, src_y});
  };
  const bool inflate_unknown = def_.inflate_unknown;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    std::vector<Cell>& bin = bins[b];
    walking = static_cast<int>(b);
    // The bin may grow while it is walked (a neighbour at the same distance).
    for (std::size_t i = 0; i < bin.size(); ++i) {
      const Cell c = bin[i];
      const std::size_t index = static_cast<std::size_t>(c.y) * w + static_cast<std::size_t>(c.x);
      if (state[index] == base) continue;
      state[index] = base;
      const std::uint8_t cost =
          cost_table[std::abs(c.x - c.src_x) * table_size + std::abs(c.y - c.src_y)];
      std::uint8_t& out = costs[index];
      const bool takes_unknown = inflate_unknown ? cost > kCostFree : cost >= kCostInscribed;
      out = (out == kCostUnknown && takes_unknown) ? cost : std::max(out, cost);
      if (c.x > 0) enqueue(index - 1, c.x - 1, c.y, c.src_x, c.src_y);
      if (c.y > 0) enqueue(index - w, c.x, c.y - 1, c.src_x, c.src_y);
      if (c.x < last_x) enqueue(index + 1, c.x + 1, c.y, c.src_x, c.src_y);
      if (c.y < last_y) enqueue(index + w, c.x, c.y + 1, c.src_x, c.src_y);
    }
  }
  for (std::vector<Cell>& bin : bins_) bin.clear();
}

}  // namespace mrpb::costmap
