#include "mrpb/ompl_local/clearance_checker.hpp"

#include <algorithm>
#include <cmath>

namespace mrpb::ompl_local {

bool ClearanceChecker::isSegmentValid(double ax, double ay, double bx, double by,
                                      double step) const {
  const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(bx - ax, by - ay) / step)));
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    if (!isValid(ax + t * (bx - ax), ay + t * (by - ay))) return false;
  }
  return true;
}

}  // namespace mrpb::ompl_local
