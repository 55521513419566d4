// Typed access to YAML fields with errors that name the file, the line and the field path
// (e.g. "tests[2].start"), so a user can fix a scenario file from the message alone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "mrpb/scenario.hpp"

namespace mrpb::scenario {

class YamlFields {
 public:
  explicit YamlFields(std::filesystem::path file) : file_(std::move(file)) {}

  // The file's YAML; throws mrpb::Error "<file>: cannot read the <what>" or
  // "<file>:<line>: not valid YAML: ...".
  static YAML::Node load(const std::filesystem::path& file, const std::string& what);

  // Throws mrpb::Error "<file>:<line>: <field>: expected <what>" (line from node, else from
  // the nearest parent that has one).
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& expected) const;

  // A required child of a map (fails if absent).
  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& field) const;
  void requireMap(const YAML::Node& node, const std::string& field) const;
  void requireSequence(const YAML::Node& node, const std::string& field) const;
  // Fails on keys of map not in the comma-separated list (catches typos).
  void allowOnly(const YAML::Node& map, const std::string& field, const std::string& keys) const;

  double number(const YAML::Node& node, const std::string& field) const;
  double positive(const YAML::Node& node, const std::string& field) const;
  // A finite number in [lo, hi].
  double bounded(const YAML::Node& node, const std::string& field, double lo, double hi) const;
  // A position component within limits::kMaxCoordinate.
  double coordinate(const YAML::Node& node, const std::string& field) const;
  // [x, y, yaw]: coordinates within the limits, the yaw normalised to (-pi, pi].
  Pose2 pose(const YAML::Node& node, const std::string& field) const;
  // A scenario or test name: limits::isPlainName (it becomes part of file names).
  std::string plainName(const YAML::Node& node, const std::string& field) const;
  int integer(const YAML::Node& node, const std::string& field) const;
  bool boolean(const YAML::Node& node, const std::string& field) const;
  std::string text(const YAML::Node& node, const std::string& field) const;
  // A sequence of exactly n numbers.
  std::vector<double> numbers(const YAML::Node& node, const std::string& field, std::size_t n,
                              const std::string& shape) const;
  // A path relative to the file's folder, made absolute.
  std::filesystem::path path(const YAML::Node& node, const std::string& field) const;

  std::optional<double> optionalNumber(const YAML::Node& map, const std::string& key,
                                       const std::string& field) const;
  // A robot block {radius, max_vx, min_vx, max_omega, acc_vx, acc_omega}, each optional.
  RobotOverrides robot(const YAML::Node& node, const std::string& field) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace mrpb::scenario
