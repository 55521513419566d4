// Planner parameter sets as text: `key=value` arguments and YAML parameter files.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mrpb {

using ParamList = std::vector<std::pair<std::string, std::string>>;

// Parses "key=value"; throws mrpb::Error quoting the argument when there is no '=' or no key.
std::pair<std::string, std::string> parseParamAssignment(std::string_view text);

// A YAML file that is either a flat mapping `key: value`, or {planner: ID, params: {...}} as
// `mrpb sweep` exports. Throws mrpb::Error naming the file and line. When the file names a
// planner, `planner` receives it (else it is left unchanged).
ParamList loadParamFile(const std::filesystem::path& file, std::string* planner = nullptr);

// Writes {planner: ID, params: {...}} atomically.
void saveParamFile(const std::filesystem::path& file, std::string_view planner,
                   const ParamList& params);

// A stable id of a parameter set: FNV-1a over the sorted key=value pairs, 12 hex digits.
std::string configId(const std::map<std::string, std::string>& params);

}  // namespace mrpb
