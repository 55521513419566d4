// planner.h compiled as strict C++17 (a plugin need not be C++20 unless it uses planner.hpp).
// Exposes the sizes it sees so the test can check them against C99 and C++20.
#include "mrpb/planner.h"

extern "C" size_t mrpb_abi_cxx17_sizeof(int which);

extern "C" size_t mrpb_abi_cxx17_sizeof(int which) {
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
    default:
      return mrpb_robot_default().struct_size;
  }
}
