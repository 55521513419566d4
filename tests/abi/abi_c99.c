/* Compiled as strict C99: the ABI header must be valid C. Exposes sizes to the C++ test so the
 * two languages are checked to agree on every struct's layout. */
#include "mrpb/planner.h"

size_t mrpb_abi_c_sizeof(int which);

size_t mrpb_abi_c_sizeof(int which) {
  switch (which) {
    case 0:
      return sizeof(mrpb_planner_descriptor);
    case 1:
      return sizeof(mrpb_observation);
    case 2:
      return sizeof(mrpb_param_info);
    case 3:
      return sizeof(mrpb_param_value);
    case 4:
      return sizeof(mrpb_robot);
    case 5:
      return sizeof(mrpb_command);
    case 6:
      return sizeof(mrpb_costmap_view);
    case 7:
      return sizeof(mrpb_scan_view);
    default: {
      mrpb_robot r = mrpb_robot_default();
      return (size_t)(r.radius * 100.0 + 0.5);
    }
  }
}
