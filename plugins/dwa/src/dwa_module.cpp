// The DWA plugin library: one planner.
#include "mrpb/dwa/dwa_plugin.hpp"

MRPB_PLANNER_PLUGIN(mrpb::dwa::Dwa)
