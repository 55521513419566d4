// planner.h compiled as C++20 (here, with planner.hpp) must lay out every struct as the C99
// and C++17 translation units do.
#include <gtest/gtest.h>

#include "mrpb/planner.h"
#include "mrpb/planner.hpp"

extern "C" size_t mrpb_abi_c_sizeof(int which);
extern "C" size_t mrpb_abi_cxx17_sizeof(int which);

TEST(Abi, StructLayoutsAgreeBetweenCAndCxx) {
  EXPECT_EQ(mrpb_abi_c_sizeof(0), sizeof(mrpb_planner_descriptor));
  EXPECT_EQ(mrpb_abi_c_sizeof(1), sizeof(mrpb_observation));
  EXPECT_EQ(mrpb_abi_c_sizeof(2), sizeof(mrpb_param_info));
  EXPECT_EQ(mrpb_abi_c_sizeof(3), sizeof(mrpb_param_value));
  EXPECT_EQ(mrpb_abi_c_sizeof(4), sizeof(mrpb_robot));
  EXPECT_EQ(mrpb_abi_c_sizeof(5), sizeof(mrpb_command));
  EXPECT_EQ(mrpb_abi_c_sizeof(6), sizeof(mrpb_costmap_view));
  EXPECT_EQ(mrpb_abi_c_sizeof(7), sizeof(mrpb_scan_view));
}

TEST(Abi, StructLayoutsAgreeBetweenCxx17AndCxx20) {
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(0), sizeof(mrpb_planner_descriptor));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(1), sizeof(mrpb_observation));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(2), sizeof(mrpb_param_info));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(3), sizeof(mrpb_param_value));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(4), sizeof(mrpb_robot));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(5), sizeof(mrpb_command));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(6), sizeof(mrpb_costmap_view));
  EXPECT_EQ(mrpb_abi_cxx17_sizeof(7), sizeof(mrpb_scan_view));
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
