// State and motion validity for a circular robot: the distance field's clearance at the centre
// must reach the robot radius plus a margin.
#pragma once

#include "mrpb/plugin/distance_field.hpp"

namespace mrpb::ompl_local {

// The local costmap's distance field is a planner-side helper of plugins/common.
using plugin::DistanceField;
using plugin::ObstacleRuleDef;

class ClearanceChecker {
 public:
  // `required` is the clearance in m a valid centre needs (robot radius + margin).
  ClearanceChecker(const DistanceField& field, double required)
      : field_(&field), required_(required) {}

  double required() const { return required_; }
  const DistanceField& field() const { return *field_; }

  bool isValid(double x, double y) const {
    return field_->containsPoint(x, y) && field_->clearance(x, y) >= required_;
  }
  // Clearance beyond the requirement, m (negative when invalid).
  double slack(double x, double y) const { return field_->clearance(x, y) - required_; }
  // The straight segment a->b, checked at spacing <= step (m), both ends included.
  bool isSegmentValid(double ax, double ay, double bx, double by, double step) const;

 private:
  const DistanceField* field_;
  double required_;
};

}  // namespace mrpb::ompl_local
