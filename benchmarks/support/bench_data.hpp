// Locating the MRPB data for benchmarks: MRPB_DATA, else ../shared/mrpb beside the repo.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>

namespace mrpb::bench {

inline std::optional<std::filesystem::path> mrpbDataDir() {
  const char* v = std::getenv("MRPB_DATA");
  std::filesystem::path p = (v != nullptr && *v != '\0') ? v : MRPB_DATA_DEFAULT_DIR;
  if (std::filesystem::is_directory(p)) return p;
  return std::nullopt;
}

}  // namespace mrpb::bench
