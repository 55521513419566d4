#include "mrpb/param_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <fstream>

#include "mrpb/error.hpp"

namespace mrpb {

std::pair<std::string, std::string> parseParamAssignment(std::string_view text) {
  auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw Error("--param '" + std::string(text) + "': expected key=value");
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

namespace {

std::string where(const std::filesystem::path& file, const YAML::Node& n) {
  return file.string() + ":" + std::to_string(n.Mark().line + 1);
}

ParamList readMapping(const std::filesystem::path& file, const YAML::Node& map) {
  if (!map.IsMap()) throw Error(where(file, map) + ": expected a mapping of parameter: value");
  ParamList out;
  for (const auto& kv : map) {
    // A key may be any YAML node; only text names a parameter.
    if (!kv.first.IsScalar())
      throw Error(where(file, kv.first) + ": expected a parameter name, found a " +
                  (kv.first.IsMap()        ? "mapping"
                   : kv.first.IsSequence() ? "list"
                                           : "null"));
    const std::string key = kv.first.Scalar();
    if (!kv.second.IsScalar())
      throw Error(where(file, kv.second) + ": parameter '" + key + "': expected a scalar value");
    out.emplace_back(key, kv.second.Scalar());
  }
  return out;
}

}  // namespace

ParamList loadParamFile(const std::filesystem::path& file, std::string* planner) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw Error(file.string() + ": cannot read parameter file");
  } catch (const YAML::Exception& e) {
    throw Error(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (root.IsNull()) return {};
  if (root.IsMap() && root["params"]) {
    const YAML::Node id = root["planner"];
    if (id && !id.IsScalar()) throw Error(where(file, id) + ": planner: expected a planner id");
    if (id && planner != nullptr) *planner = id.Scalar();
    return readMapping(file, root["params"]);
  }
  return readMapping(file, root);
}

void saveParamFile(const std::filesystem::path& file, std::string_view planner,
                   const ParamList& params) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "planner" << YAML::Value << std::string(planner);
  out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : params) out << YAML::Key << k << YAML::Value << v;
  out << YAML::EndMap << YAML::EndMap;
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream f(tmp);
    f << out.c_str() << "\n";
    if (!f) throw Error(tmp.string() + ": cannot write parameter file");
  }
  std::filesystem::rename(tmp, file);
}

std::string configId(const std::map<std::string, std::string>& params) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0x1f) * 1099511628211ull;  // separator, so "a=bc" differs from "ab=c"
  };
  for (const auto& [k, v] : params) mix(k), mix(v);
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return std::string(buf, 12);
}

}  // namespace mrpb
