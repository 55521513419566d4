#include "mrpb/plugin_catalog.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

using nlohmann::json;

std::vector<std::filesystem::path> librariesIn(const std::vector<std::filesystem::path>& dirs) {
  std::vector<std::filesystem::path> out;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.starts_with("lib") && name.ends_with(".so"))
        files.push_back(std::filesystem::absolute(e.path()).lexically_normal());
    }
    std::sort(files.begin(), files.end());
    for (auto& f : files)
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(std::move(f));
  }
  return out;
}

// Runs in the sandbox: loads the library here and describes it.
std::string describeLibrary(const std::filesystem::path& file) {
  PluginRegistry registry;
  registry.loadFile(file);
  std::vector<PlannerInfo> infos;
  for (const auto& t : registry.planners()) infos.push_back(t->info());
  return encodePlannerInfos(infos);
}

const std::string& boundedString(const json& j, const char* key, std::size_t limit) {
  const json& v = j.at(key);
  if (!v.is_string() || v.get_ref<const std::string&>().size() > limit)
    throw Error(std::string("field '") + key + "': expected a string of at most " +
                std::to_string(limit) + " bytes");
  return v.get_ref<const std::string&>();
}

double finiteNumber(const json& j, const char* key) {
  const json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw Error(std::string("field '") + key + "': expected a finite number");
  return v.get<double>();
}

constexpr std::size_t kTextLimit = kMaxPluginText + 64;

ParamInfo decodeParam(const json& j) {
  ParamInfo p;
  p.key = boundedString(j, "key", 128);
  const int kind = static_cast<int>(finiteNumber(j, "kind"));
  if (kind < MRPB_PARAM_BOOL || kind > MRPB_PARAM_CHOICE) throw Error("field 'kind': unknown");
  p.kind = static_cast<mrpb_param_kind>(kind);
  p.default_value = finiteNumber(j, "default");
  p.min_value = finiteNumber(j, "min");
  p.max_value = finiteNumber(j, "max");
  p.unit = boundedString(j, "unit", kTextLimit);
  p.help = boundedString(j, "help", kTextLimit);
  const json& choices = j.at("choices");
  if (!choices.is_array() || choices.size() > 256)
    throw Error("field 'choices': expected at most 256");
  for (const json& c : choices) {
    if (!c.is_string() || c.get_ref<const std::string&>().size() > kTextLimit)
      throw Error("field 'choices': expected strings");
    p.choices.push_back(c.get<std::string>());
  }
  return p;
}

}  // namespace

std::string encodePlannerInfos(const std::vector<PlannerInfo>& infos) {
  json out = json::array();
  for (const PlannerInfo& i : infos) {
    json params = json::array();
    for (const ParamInfo& p : i.params)
      params.push_back({{"key", p.key},
                        {"kind", static_cast<int>(p.kind)},
                        {"default", p.default_value},
                        {"min", p.min_value},
                        {"max", p.max_value},
                        {"unit", p.unit},
                        {"help", p.help},
                        {"choices", p.choices}});
    out.push_back({{"id", i.id},
                   {"name", i.name},
                   {"version", i.version},
                   {"summary", i.summary},
                   {"library", i.library.string()},
                   {"params", params},
                   {"features", i.features}});
  }
  return out.dump();
}

std::vector<PlannerInfo> decodePlannerInfos(std::string_view text) {
  std::vector<PlannerInfo> out;
  try {
    const json j = json::parse(text);
    if (!j.is_array() || j.size() > kMaxPlannersPerLibrary)
      throw Error("expected a list of at most " + std::to_string(kMaxPlannersPerLibrary));
    for (const json& e : j) {
      PlannerInfo i;
      i.id = boundedString(e, "id", 64);
      i.name = boundedString(e, "name", kTextLimit);
      i.version = boundedString(e, "version", 128);
      i.summary = boundedString(e, "summary", kTextLimit);
      i.library = boundedString(e, "library", 4096);
      const json& params = e.at("params");
      if (!params.is_array() || params.size() > 1024)
        throw Error("field 'params': expected at most 1024");
      for (const json& p : params) i.params.push_back(decodeParam(p));
      const json& features = e.at("features");
      if (!features.is_array() || features.size() > kMaxFeatures)
        throw Error("field 'features': expected at most " + std::to_string(kMaxFeatures));
      for (const json& f : features) {
        if (!f.is_string() || f.get_ref<const std::string&>().size() > 64)
          throw Error("field 'features': expected strings of at most 64 bytes");
        i.features.push_back(f.get<std::string>());
      }
      out.push_back(std::move(i));
    }
  } catch (const json::exception& e) {
    throw Error(std::string("invalid planner description: ") + e.what());
  }
  return out;
}

namespace {

using DigestContext = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

DigestContext sha256Context() {
  DigestContext ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr);
  return ctx;
}

std::string hexDigest(EVP_MD_CTX* ctx) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx, digest, &n);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) out += {hex[digest[i] >> 4], hex[digest[i] & 15]};
  return out;
}

}  // namespace

std::string fileSha256(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read");
  DigestContext ctx = sha256Context();
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    EVP_DigestUpdate(ctx.get(), buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  return hexDigest(ctx.get());
}

std::string sha256Hex(std::string_view bytes) {
  DigestContext ctx = sha256Context();
  EVP_DigestUpdate(ctx.get(), bytes.data(), bytes.size());
  return hexDigest(ctx.get());
}

SandboxDef catalogSandbox() {
  SandboxDef def;
  def.wall_limit = 30.0;
  def.cpu_limit = 30.0;
  def.memory_limit = defaultMemoryLimit(1);
  def.max_report = 16u * 1024 * 1024;
  return def;
}

PluginCatalog PluginCatalog::discover(const std::vector<std::filesystem::path>& named_files,
                                      const std::vector<std::filesystem::path>& search_dirs) {
  std::vector<std::filesystem::path> files;
  for (const auto& f : named_files) {
    if (!std::filesystem::exists(f)) throw Error(f.string() + ": plugin file not found");
    files.push_back(std::filesystem::absolute(f).lexically_normal());
  }
  const std::size_t named_count = files.size();
  for (auto& f : librariesIn(search_dirs))
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(std::move(f));

  const SandboxDef limits = catalogSandbox();
  std::vector<SandboxOutcome> outcomes(files.size());
  {
    SandboxSet set;
    std::vector<int> ids;
    for (const auto& f : files)
      ids.push_back(set.start(limits, [&f](SandboxChannel&) { return describeLibrary(f); }));
    while (set.running() > 0)
      for (auto& [id, out] : set.wait(100))
        outcomes[static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin())] =
            std::move(out);
  }

  PluginCatalog catalog;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const bool named = i < named_count;
    try {
      const SandboxOutcome& out = outcomes[i];
      if (out.end == SandboxEnd::kError) throw Error(out.message);
      if (out.end != SandboxEnd::kReported)
        throw Error(files[i].string() +
                    ": loading it failed: " + out.describe(limits, "the loader"));
      std::vector<PlannerInfo> infos = decodePlannerInfos(out.report);
      const std::string sha = fileSha256(files[i]);
      for (PlannerInfo& info : infos) {
        info.library = files[i];
        info.library_sha256 = sha;
        catalog.planners_.push_back(std::move(info));
        catalog.named_.push_back(named);
      }
    } catch (const Error& e) {
      if (named) throw;
      catalog.problems_.emplace_back(e.what());
    }
  }
  return catalog;
}

const PlannerInfo& PluginCatalog::get(std::string_view id, std::string* note) const {
  std::vector<std::size_t> named, searched;
  for (std::size_t i = 0; i < planners_.size(); ++i)
    if (planners_[i].id == id) (named_[i] ? named : searched).push_back(i);
  const std::vector<std::size_t>& pick = named.empty() ? searched : named;
  if (pick.size() > 1)
    throw Error("planner id '" + std::string(id) + "' is offered by both " +
                planners_[pick[0]].library.string() + " and " +
                planners_[pick[1]].library.string() +
                (named.empty() ? "; name the one to use with --plugin FILE"
                               : "; give only one of them with --plugin"));
  if (pick.size() == 1) {
    if (note != nullptr && !named.empty() && !searched.empty())
      *note = "planner '" + std::string(id) + "' is taken from " +
              planners_[named[0]].library.string() + " (--plugin), not from " +
              planners_[searched[0]].library.string();
    return planners_[pick[0]];
  }
  std::vector<std::string> ids;
  for (const auto& p : planners_) ids.push_back(p.id);
  std::string known;
  for (const auto& i : ids) known += (known.empty() ? "" : ", ") + i;
  const std::string hint = closestName(id, ids);
  throw Error("unknown planner '" + std::string(id) + "'" +
              (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
              " (known: " + (known.empty() ? "none found; set MRPB_PLUGIN_PATH" : known) + ")");
}

}  // namespace mrpb
