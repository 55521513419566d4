// The mrpb_ompl plugin library: the OMPL planners behind the C ABI.
#include "mrpb/ompl_local/control_planner.hpp"
#include "mrpb/ompl_local/geometric_planner.hpp"
#include "mrpb/ompl_local/teb_ompl_planner.hpp"
#include "mrpb/planner.hpp"

MRPB_PLANNER_PLUGIN(mrpb::ompl_local::GeometricPlanner, mrpb::ompl_local::ControlPlanner,
                    mrpb::ompl_local::TebOmplPlanner)
