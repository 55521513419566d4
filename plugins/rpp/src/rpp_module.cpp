// The Regulated Pure Pursuit plugin library: one planner.
#include "mrpb/rpp/rpp_plugin.hpp"

MRPB_PLANNER_PLUGIN(mrpb::rpp::Rpp)
