#include "reachability.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <queue>

namespace mrpb::generators {
namespace {

constexpr double kConnectedShare = 0.995;

template <class Visit>
void bfs(const GridInfo& info, const std::vector<std::uint8_t>& mask, std::size_t start,
         std::vector<int>& steps, Visit visit) {
  std::deque<std::size_t> queue{start};
  steps[start] = 0;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    visit(i);
    const int x = static_cast<int>(i % static_cast<std::size_t>(info.width));
    const int y = static_cast<int>(i / static_cast<std::size_t>(info.width));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!info.contains(x + dx, y + dy)) continue;
        const std::size_t j = info.index(x + dx, y + dy);
        if (mask[j] && steps[j] < 0) {
          steps[j] = steps[i] + 1;
          queue.push_back(j);
        }
      }
    }
  }
}

}  // namespace

Clearance::Clearance(const OccupancyGrid& map, double radius)
    : info_(map.info), mask_(map.info.size(), 1) {
  const int reach = static_cast<int>(std::ceil(radius / info_.resolution));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      if (std::hypot(dx, dy) * info_.resolution <= radius) stencil_.emplace_back(dx, dy);
    }
  }
  for (int y = 0; y < info_.height; ++y) {
    for (int x = 0; x < info_.width; ++x) {
      if (map.at(x, y) != kOccupancyFree) occupy(x, y);
    }
  }
  // The map's border counts as a wall: the robot must not leave the map.
  for (int x = 0; x < info_.width; ++x) occupy(x, -1), occupy(x, info_.height);
  for (int y = 0; y < info_.height; ++y) occupy(-1, y), occupy(info_.width, y);
}

void Clearance::occupy(int mx, int my) {
  for (const auto& [dx, dy] : stencil_) {
    if (info_.contains(mx + dx, my + dy)) mask_[info_.index(mx + dx, my + dy)] = 0;
  }
}

bool Clearance::clearAt(Vec2 p) const {
  return clearAt(info_.worldToMapX(p.x), info_.worldToMapY(p.y));
}

std::vector<int> Clearance::stepsFrom(Vec2 p) const {
  std::vector<int> steps(info_.size(), -1);
  if (clearAt(p))
    bfs(info_, mask_, info_.index(info_.worldToMapX(p.x), info_.worldToMapY(p.y)), steps,
        [](std::size_t) {});
  return steps;
}

std::vector<double> Clearance::routeLengthsFrom(Vec2 p) const {
  std::vector<double> length(info_.size(), -1.0);
  if (!clearAt(p)) return length;
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::size_t start = info_.index(info_.worldToMapX(p.x), info_.worldToMapY(p.y));
  length[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > length[i]) continue;
    const int x = static_cast<int>(i % static_cast<std::size_t>(info_.width));
    const int y = static_cast<int>(i / static_cast<std::size_t>(info_.width));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !clearAt(x + dx, y + dy)) continue;
        const std::size_t j = info_.index(x + dx, y + dy);
        const double next = d + std::hypot(dx, dy) * info_.resolution;
        if (length[j] < 0.0 || next < length[j]) {
          length[j] = next;
          open.push({next, j});
        }
      }
    }
  }
  return length;
}

std::pair<long, long> Clearance::largestComponent() const {
  std::vector<int> steps(info_.size(), -1);
  long largest = 0;
  long total = 0;
  for (std::size_t i = 0; i < mask_.size(); ++i) {
    if (!mask_[i] || steps[i] >= 0) continue;
    long size = 0;
    bfs(info_, mask_, i, steps, [&](std::size_t) { ++size; });
    largest = std::max(largest, size);
    total += size;
  }
  return {largest, total};
}

bool placeKeepingConnected(Canvas& canvas, Clearance& clearance,
                           const std::function<void(Canvas&)>& draw) {
  Canvas trial = canvas;
  draw(trial);
  Clearance after = clearance;
  const OccupancyGrid& before = canvas.grid();
  for (int y = 0; y < before.info.height; ++y) {
    for (int x = 0; x < before.info.width; ++x) {
      if (before.at(x, y) == kOccupancyFree && trial.grid().at(x, y) != kOccupancyFree)
        after.occupy(x, y);
    }
  }
  const auto [largest, total] = after.largestComponent();
  if (static_cast<double>(largest) < kConnectedShare * static_cast<double>(total)) return false;
  canvas = std::move(trial);
  clearance = std::move(after);
  return true;
}

}  // namespace mrpb::generators
