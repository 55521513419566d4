// Path extraction from a potential field: global_planner's GradientPath (half-cell steps down
// the interpolated gradient) and GridPath (steepest descent over the 8 neighbours).
// Points are in offset map coordinates (cell centres at integers), from the goal to the start.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "global_planner_wavefront.hpp"
#include "mrpb/geometry.hpp"

namespace mrpb::nav {

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell&) const = default;
};

class PathTracer {
 public:
  // Both return false with `why` set when the descent gets stuck or runs out of steps.
  // The first point is the goal, the last the start.
  bool gradientPath(const CellCosts& costs, const std::vector<float>& potential, Vec2 start,
                    Vec2 goal, std::vector<Vec2>& path, std::string& why);
  bool gridPath(const CellCosts& costs, const std::vector<float>& potential, Vec2 start, Vec2 goal,
                std::vector<Vec2>& path, std::string& why);

 private:
  void startCall();
  Vec2 cellGradient(const CellCosts& costs, const std::vector<float>& potential, Cell c);
  Vec2 interpolatedGradient(const CellCosts& costs, const std::vector<float>& potential, Cell c,
                            double dx, double dy);

  // Normalised gradients of the cells around the descent, cached for one call in a table that
  // maps each 64 x 64 window of cells onto itself. An entry holds a gradient of this call when
  // its stamp is generation_, so nothing needs clearing between calls. A gradient depends on
  // the potential alone, so evicting one costs time, never a result.
  struct CachedGradient {
    std::uint32_t cell = 0;
    std::uint32_t stamp = 0;
    Vec2 gradient;
  };
  std::vector<CachedGradient> cache_;
  std::uint32_t generation_ = 0;
  // The cell gradients last interpolated, at block_ and its +x, +y and +xy neighbours: the
  // descent takes about two steps per cell. Valid in this call when has_block_.
  Cell block_;
  std::array<Vec2, 4> block_gradients_;
  bool has_block_ = false;
};

}  // namespace mrpb::nav
