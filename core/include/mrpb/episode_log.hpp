// The per-control-call log of an episode, and its two file formats:
// - MRPB's 8 columns: one space-separated row per call, "t x y theta v omega d c" (SI units,
//   angles in rad, c in s), as the MRPB repository's metric program reads;
// - CSV with a header naming every LogRow field, person_d and ttc included.
// Numbers are written in the shortest form that reads back to the same double (std::to_chars),
// so a write-read round trip is bit-exact; infinities are written "inf", NaN "nan".
#pragma once

#include <filesystem>
#include <limits>
#include <span>
#include <vector>

namespace mrpb {

struct LogRow {
  double t = 0.0;      // s, simulated time of the call
  double x = 0.0;      // m, robot pose in the map frame
  double y = 0.0;      // m
  double theta = 0.0;  // rad
  double v = 0.0;      // m/s, robot velocity
  double omega = 0.0;  // rad/s
  double d = 0.0;      // m, robot centre to the closest obstacle (static and pedestrians)
  double c = 0.0;      // s, wall-clock time of the planning call
  // m, robot centre to the nearest pedestrian surface; +infinity without pedestrians.
  double person_d = std::numeric_limits<double>::infinity();
  // s, time to collision with the nearest pedestrian at constant velocities; +infinity if none.
  double ttc = std::numeric_limits<double>::infinity();

  friend bool operator==(const LogRow&, const LogRow&) = default;
};

enum class LogFormat {
  kMrpb,  // 8 columns, no header; person_d and ttc are not stored (read back as +infinity)
  kCsv,   // header "t,x,y,theta,v,omega,d,c,person_d,ttc"
};

// Both write atomically (temporary file, then rename) and throw mrpb::Error naming the file.
void writeEpisodeLog(const std::filesystem::path& path, std::span<const LogRow> rows,
                     LogFormat format);

// Throws mrpb::Error naming the file and line and what was expected. Empty lines are skipped;
// in the MRPB format, so are lines starting with '#'.
std::vector<LogRow> readEpisodeLog(const std::filesystem::path& path, LogFormat format);

}  // namespace mrpb
