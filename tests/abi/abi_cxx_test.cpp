// planner.h compiled as C++20 (here, with planner.hpp) must lay out every struct as the C99
// and C++17 translation units do.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <type_traits>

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

// Every enum of planner.h is a fixed-width typedef, so that no compiler's choice of an enum's
// size or signedness reaches the ABI.
static_assert(std::is_same_v<mrpb_status, std::int32_t>);
static_assert(std::is_same_v<mrpb_param_kind, std::int32_t>);
static_assert(std::is_same_v<mrpb_log_level, std::int32_t>);
static_assert(std::is_same_v<mrpb_geometry_kind, std::uint32_t>);
static_assert(std::is_same_v<mrpb_geometry_style, std::uint32_t>);

// The value structs without struct_size travel in arrays: their layout is frozen for ABI 1.
TEST(Abi, ValueStructsWithoutStructSizeKeepTheirFrozenLayout) {
  EXPECT_EQ(sizeof(mrpb_pose2), 3 * sizeof(double));
  EXPECT_EQ(sizeof(mrpb_twist2), 3 * sizeof(double));
  EXPECT_EQ(sizeof(mrpb_point2), 2 * sizeof(double));
  EXPECT_EQ(sizeof(mrpb_moving_obstacle), 5 * sizeof(double));
  EXPECT_EQ(offsetof(mrpb_moving_obstacle, radius), 4 * sizeof(double));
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
