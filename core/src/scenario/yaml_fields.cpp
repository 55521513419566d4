#include "yaml_fields.hpp"

#include <cmath>
#include <sstream>

#include "mrpb/error.hpp"
#include "mrpb/input_limits.hpp"

namespace mrpb::scenario {

namespace {

constexpr double kMaxRobotRadius = 10.0;  // m
constexpr double kMaxRobotRate = 1e3;     // m/s, rad/s, m/s^2, rad/s^2

}  // namespace

YAML::Node YamlFields::load(const std::filesystem::path& file, const std::string& what) {
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw Error(file.string() + ": cannot read the " + what);
  } catch (const YAML::Exception& e) {  // parse errors, and DeepRecursion on deep nesting
    throw Error(file.string() + ":" + std::to_string(e.mark.line + 1) +
                ": not valid YAML: " + e.msg);
  }
}

RobotOverrides YamlFields::robot(const YAML::Node& node, const std::string& field) const {
  requireMap(node, field);
  allowOnly(node, field, "radius,max_vx,min_vx,max_omega,acc_vx,acc_omega");
  RobotOverrides r;
  r.radius = optionalNumber(node, "radius", field);
  r.max_vx = optionalNumber(node, "max_vx", field);
  r.min_vx = optionalNumber(node, "min_vx", field);
  r.max_omega = optionalNumber(node, "max_omega", field);
  r.acc_vx = optionalNumber(node, "acc_vx", field);
  r.acc_omega = optionalNumber(node, "acc_omega", field);
  if (r.radius && !(*r.radius > 0.0 && *r.radius <= kMaxRobotRadius))
    fail(node["radius"], field + ".radius", "a radius in (0, 10] m");
  // Box2D takes these as floats: bounded, so that no speed or acceleration becomes infinite.
  for (const char* key : {"max_vx", "min_vx", "max_omega", "acc_vx", "acc_omega"})
    if (node[key]) bounded(node[key], field + "." + key, -kMaxRobotRate, kMaxRobotRate);
  return r;
}

void YamlFields::fail(const YAML::Node& node, const std::string& field,
                      const std::string& expected) const {
  std::ostringstream msg;
  msg << file_.string();
  if (node.IsDefined() && node.Mark().line >= 0) msg << ":" << node.Mark().line + 1;
  msg << ": " << field << ": expected " << expected;
  throw Error(msg.str());
}

YAML::Node YamlFields::require(const YAML::Node& map, const std::string& key,
                               const std::string& field) const {
  YAML::Node child = map[key];
  if (!child.IsDefined() || child.IsNull()) {
    fail(map, field.empty() ? key : field + "." + key, "a value (missing)");
  }
  return child;
}

void YamlFields::requireMap(const YAML::Node& node, const std::string& field) const {
  if (!node.IsMap()) fail(node, field, "a map of keys");
}

void YamlFields::requireSequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(node, field, "a list");
}

void YamlFields::allowOnly(const YAML::Node& map, const std::string& field,
                           const std::string& keys) const {
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail(kv.first, field.empty() ? "(key)" : field, "a key that is text");
    const std::string key = kv.first.Scalar();
    if (("," + keys + ",").find("," + key + ",") == std::string::npos) {
      fail(kv.first, field.empty() ? key : field + "." + key, "one of the keys " + keys);
    }
  }
}

double YamlFields::number(const YAML::Node& node, const std::string& field) const {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v)) {
    fail(node, field, "a finite number");
  }
  return v;
}

double YamlFields::positive(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (!(v > 0.0)) fail(node, field, "a positive number");
  return v;
}

double YamlFields::bounded(const YAML::Node& node, const std::string& field, double lo,
                           double hi) const {
  const double v = number(node, field);
  if (v < lo || v > hi) {
    std::ostringstream range;
    range << "a number in [" << lo << ", " << hi << "]";
    fail(node, field, range.str());
  }
  return v;
}

double YamlFields::coordinate(const YAML::Node& node, const std::string& field) const {
  const double v = number(node, field);
  if (std::abs(v) > limits::kMaxCoordinate) {
    std::ostringstream what;
    what << "a coordinate within +-" << limits::kMaxCoordinate << " m (docs/input-limits.md)";
    fail(node, field, what.str());
  }
  return v;
}

Pose2 YamlFields::pose(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) fail(node, field, "[x, y, yaw] (m, m, rad)");
  return {coordinate(node[0], field + "[0]"), coordinate(node[1], field + "[1]"),
          normalizeYaw(number(node[2], field + "[2]"))};
}

std::string YamlFields::plainName(const YAML::Node& node, const std::string& field) const {
  const std::string name = text(node, field);
  if (!limits::isPlainName(name)) {
    fail(node, field,
         "a plain name: 1 to " + std::to_string(limits::kMaxNameLength) +
             " of A-Z a-z 0-9 _ . -, not starting with . or - (it names files)");
  }
  return name;
}

int YamlFields::integer(const YAML::Node& node, const std::string& field) const {
  int v = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, v)) fail(node, field, "an integer");
  return v;
}

bool YamlFields::boolean(const YAML::Node& node, const std::string& field) const {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) fail(node, field, "true or false");
  return v;
}

std::string YamlFields::text(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "a string");
  return node.Scalar();
}

std::vector<double> YamlFields::numbers(const YAML::Node& node, const std::string& field,
                                        std::size_t n, const std::string& shape) const {
  if (!node.IsSequence() || node.size() != n) fail(node, field, shape);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
  }
  return v;
}

std::filesystem::path YamlFields::path(const YAML::Node& node, const std::string& field) const {
  const std::filesystem::path p = text(node, field);
  if (p.empty()) fail(node, field, "a file path");
  const std::filesystem::path full =
      p.is_absolute() ? p : std::filesystem::absolute(file_).parent_path() / p;
  if (const auto problem = limits::regularFileProblem(full)) {
    fail(node, field,
         "an existing file (" + full.lexically_normal().string() + ": " + *problem + ")");
  }
  return full.lexically_normal();
}

std::optional<double> YamlFields::optionalNumber(const YAML::Node& map, const std::string& key,
                                                 const std::string& field) const {
  const YAML::Node child = map[key];
  if (!child.IsDefined()) return std::nullopt;
  return number(child, field.empty() ? key : field + "." + key);
}

}  // namespace mrpb::scenario
