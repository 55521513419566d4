// The per-control-call log of an episode, and its two file formats:
// - MRPB's 8 columns: one space-separated row per call, "t x y theta v omega d c" (SI units,
//   angles in rad, c in s), as the MRPB repository's metric program reads; its d is MRPB's own
//   clearance (d_mrpb), so that program gives MRPB's numbers;
// - CSV with a header naming every LogRow field.
// Numbers are written in the shortest form that reads back to the same double (std::to_chars),
// so a write-read round trip is bit-exact; infinities are written "inf", NaN "nan".
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <span>
#include <vector>

namespace mrpb {

// One row per plan() call. Clearances are measured to the truth's obstacle surface (the squares
// of its obstacle cells, as Box2D has them; mrpb/surface_distance.hpp) and to the pedestrians'
// discs, from the robot's centre.
struct LogRow {
  double t = 0.0;      // s, simulated time of the call
  double x = 0.0;      // m, robot pose in the map frame
  double y = 0.0;      // m
  double theta = 0.0;  // rad
  double v = 0.0;      // m/s, robot velocity
  double omega = 0.0;  // rad/s
  double d = 0.0;      // m, clearance at the call
  double c = 0.0;      // s, wall-clock time of the planning call
  // m, robot centre to the nearest pedestrian surface; +infinity without pedestrians.
  double person_d = std::numeric_limits<double>::infinity();
  // s, time to collision with the nearest pedestrian at constant velocities; +infinity if none.
  double ttc = std::numeric_limits<double>::infinity();
  // m, the smallest clearance from this call until the next, at every world step (+infinity
  // when not measured: then d stands for the interval).
  double d_min = std::numeric_limits<double>::infinity();
  // m, MRPB's clearance at the call: a Euclidean distance transform to the obstacle cells'
  // centres, bicubically interpolated, and the pedestrians as in d. NaN when not measured.
  double d_mrpb = std::numeric_limits<double>::quiet_NaN();
  // m, distance travelled from this call until the next, summed over world steps. NaN when not
  // measured.
  double travel = std::numeric_limits<double>::quiet_NaN();

  friend bool operator==(const LogRow&, const LogRow&) = default;
};

struct LogField {
  const char* name;
  double LogRow::*member;
};
// Every field of LogRow, in the order of the CSV format and the results database.
inline constexpr std::array<LogField, 13> kLogFields = {{{"t", &LogRow::t},
                                                         {"x", &LogRow::x},
                                                         {"y", &LogRow::y},
                                                         {"theta", &LogRow::theta},
                                                         {"v", &LogRow::v},
                                                         {"omega", &LogRow::omega},
                                                         {"d", &LogRow::d},
                                                         {"c", &LogRow::c},
                                                         {"person_d", &LogRow::person_d},
                                                         {"ttc", &LogRow::ttc},
                                                         {"d_min", &LogRow::d_min},
                                                         {"d_mrpb", &LogRow::d_mrpb},
                                                         {"travel", &LogRow::travel}}};

enum class LogFormat {
  kMrpb,  // 8 columns, no header: t x y theta v omega d_mrpb c (d_mrpb is read into d as well)
  kCsv,   // header naming the kLogFields columns; t..c required, the others optional
};

// Both write atomically (temporary file, then rename) and throw mrpb::Error naming the file.
void writeEpisodeLog(const std::filesystem::path& path, std::span<const LogRow> rows,
                     LogFormat format);

// Throws mrpb::Error naming the file and line and what was expected. Empty lines are skipped;
// in the MRPB format, so are lines starting with '#'.
std::vector<LogRow> readEpisodeLog(const std::filesystem::path& path, LogFormat format);

}  // namespace mrpb
