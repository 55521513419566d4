// The MPPI plugin library: one planner.
#include "mrpb/mppi/mppi_plugin.hpp"

MRPB_PLANNER_PLUGIN(mrpb::mppi::Mppi)
