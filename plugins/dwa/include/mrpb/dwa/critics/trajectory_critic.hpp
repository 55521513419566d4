// One term of DWA's trajectory cost (base_local_planner TrajectoryCostFunction): a score >= 0,
// weighted by scale(), or a negative value that rejects the trajectory.
#pragma once

#include "mrpb/dwa/trajectory.hpp"

namespace mrpb::dwa {

class TrajectoryCritic {
 public:
  virtual ~TrajectoryCritic() = default;
  virtual double score(const Trajectory& traj) const = 0;
  double scale() const { return scale_; }
  void setScale(double scale) { scale_ = scale; }

 private:
  double scale_ = 1.0;
};

}  // namespace mrpb::dwa
