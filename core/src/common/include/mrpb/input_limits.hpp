// The limits every input is checked against before anything is allocated or simulated, and the
// checks that apply them (docs/input-limits.md). Each limit is far beyond any real map or
// scenario; they exist so that a hostile or corrupt file becomes one clean mrpb::Error instead
// of a huge allocation, an int overflow, a Box2D assertion or a hang.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "mrpb/geometry.hpp"
#include "mrpb/grid.hpp"

namespace mrpb::limits {

// |x| and |y| of every position, map corner and shape (m). Box2D computes in float, whose step
// at 10 km is about a millimetre; anything larger would lose the robot's geometry.
inline constexpr double kMaxCoordinate = 1e4;
// Cells of one grid (map image, rasterised world, generated map): 4096 x 4096. An episode keeps
// several grids and distance fields of the map's size, about 60 bytes per cell in all.
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 24;
// Cells along one side of a grid.
inline constexpr int kMaxGridSide = 1 << 16;
inline constexpr int kMaxLaserBeams = 1 << 16;
inline constexpr double kMaxLaserRange = 1000.0;  // m
// Nesting of <model> elements in a Gazebo world (real worlds nest two or three).
inline constexpr int kMaxModelDepth = 64;
// Characters of a scenario or test name.
inline constexpr std::size_t kMaxNameLength = 64;
// Simulated seconds (time limits, pedestrian script times) and wall-clock seconds per episode.
inline constexpr double kMaxSeconds = 1e6;
// Seeds are stored in SQLite's signed 64-bit INTEGER, so they stop at 2^63 - 1.
inline constexpr std::uint64_t kMaxSeed = (std::uint64_t{1} << 63) - 1;

// Whether `name` is a plain name: 1..kMaxNameLength characters of [A-Za-z0-9_.-], the first a
// letter, digit or '_'. Such a name is safe as a file name (no '/', no "..", no leading '.').
bool isPlainName(std::string_view name);
// Throws mrpb::Error "<where>: expected a plain name ..." unless isPlainName(name).
void requirePlainName(std::string_view name, const std::string& where);

// Throws mrpb::Error "<where>: ..." unless v is finite with |v| <= kMaxCoordinate.
double checkedCoordinate(double v, const std::string& where);
// Finite x, y within kMaxCoordinate and a finite yaw, which comes back normalised to (-pi, pi].
Pose2 checkedPose(const Pose2& p, const std::string& where);
// Whether (x, y) lies inside the grid's rectangle (checked in doubles: no int overflow).
bool insideGrid(const GridInfo& g, double x, double y);
// Throws mrpb::Error "<where>: ..." unless the grid's cell count, sides, resolution and corners
// are within the limits above; call it before allocating a grid of this shape.
void checkGridShape(double width, double height, double resolution, double origin_x,
                    double origin_y, const std::string& where);
// Why `file` cannot be read as a regular file ("not found", "not a regular file", or the system's
// reason, such as "File name too long"), or nullopt if it can. Never throws: a name from a file
// the user wrote is input, and std::filesystem's throwing checks would escape as a non-mrpb error.
std::optional<std::string> regularFileProblem(const std::filesystem::path& file);

}  // namespace mrpb::limits
