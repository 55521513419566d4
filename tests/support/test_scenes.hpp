// Small scenes written on the fly for tests that need a scenario but not the MRPB data.
#pragma once

#include <gtest/gtest.h>
#include <filesystem>

#include <fstream>
#include <string>

#include "mrpb/grid.hpp"
#include "mrpb/map_io.hpp"

namespace mrpb::testing {

// A fresh empty folder under the system temp dir, unique per test.
inline std::filesystem::path freshDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("mrpb-" + name + "-" + info->test_suite_name() + "-" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A 8 x 3 m corridor (0.05 m cells, walls around) with `tests` tests from x = 1 to x = 7, each
// in its own lane.
inline std::filesystem::path writeCorridorScenario(const std::filesystem::path& dir, int tests = 1,
                                                   const std::string& name = "corridor") {
  OccupancyGrid map(GridInfo{160, 60, 0.05, 0.0, 0.0}, kOccupancyFree);
  for (int x = 0; x < 160; ++x) map.at(x, 0) = map.at(x, 59) = kOccupancyOccupied;
  for (int y = 0; y < 60; ++y) map.at(0, y) = map.at(159, y) = kOccupancyOccupied;
  saveMap(map, dir / (name + "_map.yaml"));
  std::ofstream f(dir / (name + ".yaml"));
  f << "name: " << name << "\nfamily: static\ndescription: test corridor\ntruth:\n  map: " << name
    << "_map.yaml\ntests:\n";
  for (int i = 1; i <= tests; ++i) {
    const double y = 0.6 + 1.8 * i / (tests + 1);  // lanes across the corridor
    f << "  - name: test" << i << "\n    start: [1.0, " << y << ", 0.0]\n    goal: [7.0, " << y
      << ", 0.0]\n";
  }
  return dir / (name + ".yaml");
}

}  // namespace mrpb::testing
