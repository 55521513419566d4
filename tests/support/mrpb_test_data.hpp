// Locating the MRPB scenario data for end-to-end tests and benchmarks.
// MRPB_DATA wins; else MRPB_DATA_DEFAULT (set by CTest to ../shared/mrpb beside the repo).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>

#include <gtest/gtest.h>

namespace mrpb::testing {

inline std::optional<std::filesystem::path> mrpbDataDir() {
  for (const char* var : {"MRPB_DATA", "MRPB_DATA_DEFAULT"}) {
    const char* v = std::getenv(var);
    if (v != nullptr && *v != '\0' && std::filesystem::is_directory(v))
      return std::filesystem::path(v);
  }
  return std::nullopt;
}

}  // namespace mrpb::testing

// Skips the current test, with a message, when the MRPB data is not present.
#define MRPB_REQUIRE_DATA(dir_var)                                     \
  const auto dir_var##_opt = ::mrpb::testing::mrpbDataDir();           \
  if (!dir_var##_opt)                                                  \
    GTEST_SKIP() << "MRPB data not found: set MRPB_DATA to a copy of " \
                    "the MRPB scenario data (../shared/mrpb)";         \
  const std::filesystem::path dir_var = *dir_var##_opt
