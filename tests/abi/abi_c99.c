/* Compiled as strict C99: the ABI header must be valid C. Exposes sizes to the C++ test so the
 * two languages are checked to agree on every struct's layout. */
#include "mrpb/planner.h"

size_t mrpb_abi_c_sizeof(int which);

size_t mrpb_abi_c_sizeof(int which) {
  switch (which) {
#define MRPB_ABI_STRUCT(index, type) \
  case index:                        \
    return sizeof(type);
#include "abi_structs.inc"
#undef MRPB_ABI_STRUCT
    default: {
      mrpb_robot r = mrpb_robot_default();
      return (size_t)(r.radius * 100.0 + 0.5);
    }
  }
}
