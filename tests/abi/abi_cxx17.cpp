// planner.h compiled as strict C++17 (a plugin need not be C++20 unless it uses planner.hpp).
// Exposes the sizes it sees so the test can check them against C99 and C++20.
#include "mrpb/planner.h"

extern "C" size_t mrpb_abi_cxx17_sizeof(int which);

extern "C" size_t mrpb_abi_cxx17_sizeof(int which) {
  switch (which) {
#define MRPB_ABI_STRUCT(index, type) \
  case index:                        \
    return sizeof(type);
#include "abi_structs.inc"
#undef MRPB_ABI_STRUCT
    default:
      return mrpb_robot_default().struct_size;
  }
}
