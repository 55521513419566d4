// The shipped C example must answer every finite observation in bounded time: its angle
// wrapping once looped forever on a goal yaw of 1e300 (subtracting 2 pi changes nothing there).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "mrpb/planner.h"

namespace {

const std::filesystem::path kPlugin =
    std::filesystem::path(MRPB_PLUGIN_BUILD_DIR) / "libmrpb_pure_pursuit_c.so";

const mrpb_planner_descriptor* descriptor() {
  void* lib = dlopen(kPlugin.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) return nullptr;
  auto entry = reinterpret_cast<mrpb_planner_entry_fn>(dlsym(lib, "mrpb_planner_entry_v1"));
  return entry != nullptr ? entry(0) : nullptr;
}

// Runs one plan() on the observation in a child that SIGALRM ends after 5 s; true when it
// returned (whatever it answered).
bool planReturns(mrpb_pose2 pose, mrpb_pose2 goal, double resolution) {
  const mrpb_planner_descriptor* d = descriptor();
  if (d == nullptr) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    alarm(5);
    const mrpb_robot robot = mrpb_robot_default();
    mrpb_planner* p = d->create(d, &robot, nullptr);
    std::vector<std::uint8_t> cells(40 * 40, 0);
    std::vector<mrpb_pose2> path = {pose, {pose.x + 1.0, pose.y, 0.0}, goal};
    const mrpb_path_view view{sizeof(mrpb_path_view), 3, path.data()};
    d->reset(p, 1);
    d->set_global_path(p, &view);
    mrpb_observation obs{};
    obs.struct_size = sizeof obs;
    obs.pose = pose;
    obs.goal = goal;
    obs.local_costmap = {
        sizeof(mrpb_costmap_view), 40, 40, resolution, pose.x - 1.0, pose.y - 1.0, cells.data()};
    obs.global_path = view;
    mrpb_command cmd{sizeof cmd, {0, 0, 0}};
    d->plan(p, &obs, &cmd);
    d->destroy(p);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(PurePursuitInputs, AHugeGoalYawAtTheGoalDoesNotLoop) {
  ASSERT_NE(descriptor(), nullptr) << kPlugin;
  EXPECT_TRUE(planReturns({1, 1, 0}, {1.05, 1, 1e300}, 0.05));
  EXPECT_TRUE(planReturns({1, 1, -1e300}, {1.05, 1, 0}, 0.05));
}

TEST(PurePursuitInputs, FarPosesAndTinyCellsDoNotLoopOrOverflow) {
  EXPECT_TRUE(planReturns({1e300, -1e300, 0}, {-1e300, 1e300, 0}, 0.05));
  EXPECT_TRUE(planReturns({0, 0, 0}, {5, 0, 0}, 1e-300));
}

}  // namespace
