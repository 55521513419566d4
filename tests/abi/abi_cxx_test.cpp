// planner.h compiled as C++20 (here, with planner.hpp) must lay out every struct as the C99
// and C++17 translation units do.
#include <gtest/gtest.h>

#include "mrpb/planner.h"
#include "mrpb/planner.hpp"

extern "C" size_t mrpb_abi_c_sizeof(int which);
extern "C" size_t mrpb_abi_cxx17_sizeof(int which);

TEST(Abi, StructLayoutsAgreeBetweenCAndCxx) {
#define MRPB_ABI_STRUCT(index, type) EXPECT_EQ(mrpb_abi_c_sizeof(index), sizeof(type)) << #type;
#include "abi_structs.inc"
#undef MRPB_ABI_STRUCT
}

TEST(Abi, StructLayoutsAgreeBetweenCxx17AndCxx20) {
#define MRPB_ABI_STRUCT(index, type) EXPECT_EQ(mrpb_abi_cxx17_sizeof(index), sizeof(type)) << #type;
#include "abi_structs.inc"
#undef MRPB_ABI_STRUCT
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(99), sizeof(mrpb_robot));  // mrpb_robot_default() as C++17
}

TEST(Abi, RobotDefaultIsThePapersRobot) {
  mrpb_robot r = mrpb_robot_default();
  EXPECT_EQ(r.struct_size, sizeof(mrpb_robot));
  EXPECT_DOUBLE_EQ(r.radius, 0.17);
  EXPECT_DOUBLE_EQ(r.max_vx, 0.55);
  EXPECT_DOUBLE_EQ(r.min_vx, -0.2);
  EXPECT_DOUBLE_EQ(r.max_omega, 1.0);
  EXPECT_DOUBLE_EQ(r.acc_vx, 2.5);
  EXPECT_DOUBLE_EQ(r.acc_omega, 3.2);
  EXPECT_DOUBLE_EQ(r.control_period, 0.2);
  EXPECT_EQ(mrpb_abi_c_sizeof(99), 17u);
}
