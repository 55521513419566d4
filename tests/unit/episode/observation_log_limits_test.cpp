// An observation log (mrpb record, MRPB_OBSERVATIONS for the benchmarks) whose array length
// promises more than the file holds is refused before the array is allocated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>

#include "mrpb/error.hpp"
#include "mrpb/observation_log.hpp"

namespace mrpb {
namespace {

template <class T>
void put(std::ofstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}

TEST(ObservationLogLimits, ALengthBeyondTheFileIsRefusedWithoutAllocating) {
  const auto file =
      std::filesystem::temp_directory_path() / ("mrpb_obs_" + std::to_string(getpid()) + ".obs");
  {
    std::ofstream out(file, std::ios::binary);
    out.write("MRPBOBS1", 8);
    put(out, mrpb_robot_default());
    put(out, std::uint32_t{1});  // one record
    put(out, 0.0);               // time
    put(out, mrpb_pose2{}), put(out, mrpb_pose2{}), put(out, mrpb_twist2{});
    put(out, std::uint32_t{16384}), put(out, std::uint32_t{16384});  // a 256 MB costmap
    put(out, 0.05), put(out, 0.0), put(out, 0.0);
    put(out, std::uint32_t{16384u * 16384u});  // its length, and no cells after it
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    ObservationLog::load(file);
    ADD_FAILURE() << "the log was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("beyond the end of the file"));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.1);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace mrpb
