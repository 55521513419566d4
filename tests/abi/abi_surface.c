/* The planner ABI as one exported function whose parameters reach every struct of planner.h, so
 * that abi-dumper, which reads the DWARF of exported symbols only, sees all of them. Built with
 * -g -Og by abi_check.sh against whichever copy of the header is under test. */
#include "mrpb/planner.h"

MRPB_PLUGIN_EXPORT void mrpb_abi_surface(
    const mrpb_planner_descriptor* descriptor, const mrpb_observation* observation,
    const mrpb_command* command, const mrpb_param_value* value, const mrpb_host* host,
    const mrpb_host_log* log, const mrpb_host_episode* episode, const mrpb_host_clock* clock,
    const mrpb_stats_extension* stats, const mrpb_debug_geometry_extension* geometry,
    const mrpb_debug_geometry* drawn, mrpb_planner_entry_fn entry);

MRPB_PLUGIN_EXPORT void mrpb_abi_surface(
    const mrpb_planner_descriptor* descriptor, const mrpb_observation* observation,
    const mrpb_command* command, const mrpb_param_value* value, const mrpb_host* host,
    const mrpb_host_log* log, const mrpb_host_episode* episode, const mrpb_host_clock* clock,
    const mrpb_stats_extension* stats, const mrpb_debug_geometry_extension* geometry,
    const mrpb_debug_geometry* drawn, mrpb_planner_entry_fn entry) {
  (void)descriptor, (void)observation, (void)command, (void)value, (void)host, (void)log;
  (void)episode, (void)clock, (void)stats, (void)geometry, (void)drawn, (void)entry;
}
