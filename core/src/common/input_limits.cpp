#include "mrpb/input_limits.hpp"

#include <cmath>
#include <cstdio>

#include "mrpb/error.hpp"

namespace mrpb::limits {

namespace {

bool isNameChar(char c, bool first) {
  const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  return alnum || c == '_' || (!first && (c == '.' || c == '-'));
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool isPlainName(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength) return false;
  for (std::size_t i = 0; i < name.size(); ++i)
    if (!isNameChar(name[i], i == 0)) return false;
  return true;
}

void requirePlainName(std::string_view name, const std::string& where) {
  if (isPlainName(name)) return;
  throw Error(where + ": expected a plain name (1 to " + std::to_string(kMaxNameLength) +
              " of the characters A-Z a-z 0-9 _ . -, not starting with . or -), found '" +
              std::string(name.substr(0, 2 * kMaxNameLength)) + "'");
}

double checkedCoordinate(double v, const std::string& where) {
  if (!std::isfinite(v))
    throw Error(where + ": expected a finite coordinate (m), found " + number(v));
  if (std::abs(v) > kMaxCoordinate)
    throw Error(where + ": expected a coordinate within +-" + number(kMaxCoordinate) +
                " m, found " + number(v));
  return v;
}

Pose2 checkedPose(const Pose2& p, const std::string& where) {
  if (!std::isfinite(p.theta))
    throw Error(where + ": expected a finite yaw (rad), found " + number(p.theta));
  return {checkedCoordinate(p.x, where + " x"), checkedCoordinate(p.y, where + " y"),
          normalizeYaw(p.theta)};
}

bool insideGrid(const GridInfo& g, double x, double y) {
  const double fx = (x - g.origin_x) / g.resolution;
  const double fy = (y - g.origin_y) / g.resolution;
  return fx >= 0.0 && fy >= 0.0 && fx < g.width && fy < g.height;
}

void checkGridShape(double width, double height, double resolution, double origin_x,
                    double origin_y, const std::string& where) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw Error(where + ": expected a positive finite resolution (m per cell), found " +
                number(resolution));
  // The corner first: a grid whose corner is at 1e300 m is wrong there, whatever its size.
  checkedCoordinate(origin_x, where + ": origin x");
  checkedCoordinate(origin_y, where + ": origin y");
  if (!(width >= 1.0 && height >= 1.0 && width <= kMaxGridSide && height <= kMaxGridSide) ||
      width * height > static_cast<double>(kMaxGridCells)) {
    throw Error(where + ": a grid of " + number(width) + " x " + number(height) +
                " cells is beyond the limit of " + std::to_string(kMaxGridCells) + " cells and " +
                std::to_string(kMaxGridSide) + " per side (docs/input-limits.md)");
  }
  checkedCoordinate(origin_x + width * resolution, where + ": far corner x");
  checkedCoordinate(origin_y + height * resolution, where + ": far corner y");
}

std::optional<std::string> regularFileProblem(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(file, ec);
  if (st.type() == std::filesystem::file_type::not_found) return "not found";
  if (ec) return ec.message();
  if (st.type() != std::filesystem::file_type::regular) return "not a regular file";
  return std::nullopt;
}

}  // namespace mrpb::limits
