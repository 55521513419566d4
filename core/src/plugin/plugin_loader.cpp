#include "mrpb/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "../common/install_layout.hpp"
#include "mrpb/error.hpp"

namespace mrpb {

// Owns a dlopen handle; closing it invalidates every descriptor the library returned, so
// PlannerType and instances hold a shared_ptr to it. RTLD_NODELETE keeps the code mapped after
// dlclose: a thread a plugin left running must not jump into unmapped memory.
class PluginLibrary {
 public:
  explicit PluginLibrary(const std::filesystem::path& path) : path_(path) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (handle_ == nullptr) {
      const char* why = dlerror();
      throw Error(path.string() + ": cannot load plugin: " + (why ? why : "unknown dlopen error"));
    }
  }
  ~PluginLibrary() { dlclose(handle_); }
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  void* symbol(const char* name) const { return dlsym(handle_, name); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  void* handle_ = nullptr;
};

namespace {

// A library exporting another major's entry names its ABI, so the error can say which.
int otherAbiMajor(const PluginLibrary& lib) {
  for (int major = 0; major <= 16; ++major) {
    if (major == MRPB_PLANNER_ABI_MAJOR) continue;
    std::string name = "mrpb_planner_entry_v" + std::to_string(major);
    if (lib.symbol(name.c_str()) != nullptr) return major;
  }
  return -1;
}

std::string formatReal(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, end);
}

bool isIdentifier(std::string_view s, std::string_view extra) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [&](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           extra.find(c) != std::string_view::npos;
  });
}

// descriptor.features up to its NULL; throws naming the entry that breaks planner.h's rules.
std::vector<std::string> copyFeatures(const char* const* features, const std::string& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; features != nullptr && features[i] != nullptr; ++i) {
    if (i == kMaxFeatures)
      throw Error(where + ": features has more than " + std::to_string(kMaxFeatures) +
                  " entries (or no NULL at its end)");
    std::string f = pluginText(features[i], 65);
    if (!isIdentifier(f, "-") || f.find('_') != std::string::npos)
      throw Error(where + ": features[" + std::to_string(i) + "] '" + f +
                  "' is not of [a-z0-9-]+ (at most 64 characters)");
    out.push_back(std::move(f));
  }
  return out;
}

ParamInfo copyParam(const mrpb_param_info& p) {
  ParamInfo info;
  info.key = pluginText(p.key, 65);
  info.kind = p.kind;
  info.default_value = p.default_value;
  info.min_value = p.min_value;
  info.max_value = p.max_value;
  info.unit = pluginText(p.unit);
  info.help = pluginText(p.help);
  for (uint32_t i = 0; p.choices != nullptr && i < p.choice_count && i < 256; ++i)
    info.choices.push_back(pluginText(p.choices[i]));
  return info;
}

// What planner.h requires of a declared parameter, or "" when it holds.
std::string paramProblem(const ParamInfo& p, uint32_t choice_count) {
  if (!isIdentifier(p.key, ".")) return "key '" + p.key + "' is not of [a-z0-9_.]+ (at most 64)";
  if (p.kind < MRPB_PARAM_BOOL || p.kind > MRPB_PARAM_CHOICE)
    return "unknown kind " + std::to_string(static_cast<int>(p.kind));
  if (!std::isfinite(p.default_value) || !std::isfinite(p.min_value) || !std::isfinite(p.max_value))
    return "default, min and max must be finite";
  if (p.kind == MRPB_PARAM_CHOICE) {
    if (p.choices.empty() || choice_count > 256 || p.choices.size() != choice_count)
      return "a choice needs 1 to 256 non-NULL choices";
    if (p.default_value != std::floor(p.default_value) || p.default_value < 0 ||
        p.default_value >= static_cast<double>(p.choices.size()))
      return "default index " + formatReal(p.default_value) + " is not one of its choices";
    return "";
  }
  if (p.kind == MRPB_PARAM_BOOL && p.default_value != 0.0 && p.default_value != 1.0)
    return "a boolean's default must be 0 or 1";
  if (p.kind == MRPB_PARAM_INT && p.default_value != std::floor(p.default_value))
    return "an integer's default must be an integer";
  if (p.kind != MRPB_PARAM_BOOL &&
      !(p.min_value <= p.default_value && p.default_value <= p.max_value))
    return "default " + formatReal(p.default_value) + " is outside its range [" +
           formatReal(p.min_value) + ", " + formatReal(p.max_value) + "]";
  return "";
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string ParamInfo::defaultText() const {
  switch (kind) {
    case MRPB_PARAM_BOOL:
      return default_value != 0.0 ? "true" : "false";
    case MRPB_PARAM_INT:
      return std::to_string(static_cast<long long>(default_value));
    case MRPB_PARAM_DOUBLE:
      return formatReal(default_value);
    case MRPB_PARAM_CHOICE: {
      auto i = static_cast<std::size_t>(default_value);
      return i < choices.size() ? choices[i] : "";
    }
  }
  return "";
}

const ParamInfo* PlannerInfo::findParam(std::string_view key) const {
  auto it =
      std::find_if(params.begin(), params.end(), [&](const ParamInfo& p) { return p.key == key; });
  return it == params.end() ? nullptr : &*it;
}

std::string pluginText(const char* text, std::size_t limit) {
  if (text == nullptr) return "";
  const std::size_t n = strnlen(text, limit);
  std::string out(text, n);
  if (n == limit) out += " [cut at " + std::to_string(limit) + " bytes]";
  return out;
}

PlannerType::PlannerType(std::shared_ptr<PluginLibrary> library,
                         const mrpb_planner_descriptor* descriptor)
    : library_(std::move(library)), descriptor_(descriptor) {
  const mrpb_planner_descriptor& d = *descriptor;
  info_.id = pluginText(d.id, 65);
  const std::string where = library_->path().string() + ": planner '" + info_.id + "'";
  if (!isIdentifier(info_.id, ""))
    throw Error(where + ": id is not of [a-z0-9_]+ (at most 64 characters)");
  info_.name = pluginText(d.name);
  info_.version = pluginText(d.version, 65);
  info_.summary = pluginText(d.summary);
  info_.library = library_->path();
  info_.features = copyFeatures(d.features, where);
  if (d.param_count > 1024)
    throw Error(where + ": declares " + std::to_string(d.param_count) +
                " parameters, more than the 1024 the host accepts");
  if (d.param_count > 0 && d.params == nullptr)
    throw Error(where + ": declares " + std::to_string(d.param_count) +
                " parameters but params is NULL");
  for (uint32_t i = 0; i < d.param_count; ++i) {
    const mrpb_param_info& p = d.params[i];
    const std::string at = where + " parameter " + std::to_string(i);
    if (p.struct_size < sizeof(mrpb_param_info))
      throw Error(at + ": mrpb_param_info.struct_size " + std::to_string(p.struct_size) +
                  " is smaller than ABI 1.0's " + std::to_string(sizeof(mrpb_param_info)));
    ParamInfo info = copyParam(p);
    if (const std::string why = paramProblem(info, p.choice_count); !why.empty())
      throw Error(at + " ('" + info.key + "'): " + why);
    if (info_.findParam(info.key) != nullptr)
      throw Error(at + ": key '" + info.key + "' is declared twice");
    info_.params.push_back(std::move(info));
  }
}

std::string closestName(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    std::size_t d = editDistance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

namespace {

[[noreturn]] void badValue(const PlannerInfo& type, const ParamInfo& p, std::string_view text,
                           const std::string& expected) {
  throw Error("planner '" + type.id + "': parameter '" + p.key + "' = '" + std::string(text) +
              "': expected " + expected);
}

bool parseBool(std::string_view t, bool& out) {
  if (t == "true" || t == "1" || t == "yes" || t == "on") return out = true, true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return out = false, true;
  return false;
}

std::string rangeText(const ParamInfo& p) {
  return "in [" + formatReal(p.min_value) + ", " + formatReal(p.max_value) + "]";
}

}  // namespace

mrpb_param_value parseParamValue(const PlannerInfo& type, std::string_view key,
                                 std::string_view text, std::string& choice_storage) {
  const ParamInfo* p = type.findParam(key);
  if (p == nullptr) {
    std::vector<std::string> keys;
    for (const ParamInfo& q : type.params) keys.push_back(q.key);
    std::string hint = closestName(key, keys);
    throw Error("planner '" + type.id + "' has no parameter '" + std::string(key) + "'" +
                (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                " (`mrpb plugins` lists them)");
  }
  mrpb_param_value v{};
  v.struct_size = sizeof(mrpb_param_value);
  v.kind = p->kind;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  switch (p->kind) {
    case MRPB_PARAM_BOOL: {
      bool b = false;
      if (!parseBool(text, b)) badValue(type, *p, text, "a boolean (true/false)");
      v.boolean = b ? 1 : 0;
      break;
    }
    case MRPB_PARAM_INT: {
      long long i = 0;
      auto [end, ec] = std::from_chars(first, last, i);
      if (ec != std::errc() || end != last) badValue(type, *p, text, "an integer");
      if (i < p->min_value || i > p->max_value)
        badValue(type, *p, text, "an integer " + rangeText(*p));
      v.integer = i;
      break;
    }
    case MRPB_PARAM_DOUBLE: {
      double d = 0.0;
      auto [end, ec] = std::from_chars(first, last, d);
      if (ec != std::errc() || end != last || !std::isfinite(d))
        badValue(type, *p, text, "a real number");
      if (d < p->min_value || d > p->max_value)
        badValue(type, *p, text, "a number " + rangeText(*p));
      v.real = d;
      break;
    }
    case MRPB_PARAM_CHOICE: {
      if (std::find(p->choices.begin(), p->choices.end(), text) == p->choices.end()) {
        std::string list;
        for (const std::string& c : p->choices) list += (list.empty() ? "" : ", ") + c;
        badValue(type, *p, text, "one of " + list);
      }
      choice_storage = std::string(text);
      v.choice = choice_storage.c_str();
      break;
    }
  }
  return v;
}

std::map<std::string, std::string> resolveParamValues(
    const PlannerInfo& planner, const std::vector<std::pair<std::string, std::string>>& params) {
  std::map<std::string, std::string> values;
  for (const ParamInfo& p : planner.params) values[p.key] = p.defaultText();
  std::string storage;
  for (const auto& [key, text] : params) {
    parseParamValue(planner, key, text, storage);
    values[key] = text;
  }
  return values;
}

std::vector<std::filesystem::path> PluginRegistry::defaultSearchPath() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("MRPB_PLUGIN_PATH")) {
    std::stringstream ss(env);
    for (std::string dir; std::getline(ss, dir, ':');)
      if (!dir.empty()) dirs.emplace_back(dir);
  }
  // An installed mrpb uses its own plugins, never those of the build tree it was made in.
  if (std::filesystem::path installed = installedDir(MRPB_PLUGIN_INSTALL_DIR); !installed.empty()) {
    dirs.push_back(installed);
    return dirs;
  }
  dirs.emplace_back(MRPB_PLUGIN_BUILD_DIR);
  dirs.emplace_back(MRPB_PLUGIN_INSTALL_DIR);
  return dirs;
}

namespace {

// planner.h's function pointers, by name, for a message that says which one is missing.
std::string nullFunction(const mrpb_planner_descriptor& d) {
  const std::pair<const char*, const void*> fns[] = {
      {"create", reinterpret_cast<const void*>(d.create)},
      {"destroy", reinterpret_cast<const void*>(d.destroy)},
      {"set_param", reinterpret_cast<const void*>(d.set_param)},
      {"reset", reinterpret_cast<const void*>(d.reset)},
      {"set_global_path", reinterpret_cast<const void*>(d.set_global_path)},
      {"plan", reinterpret_cast<const void*>(d.plan)},
      {"last_error", reinterpret_cast<const void*>(d.last_error)},
      {"get_extension", reinterpret_cast<const void*>(d.get_extension)}};
  for (const auto& [name, fn] : fns)
    if (fn == nullptr) return name;
  return "";
}

void checkDescriptor(const mrpb_planner_descriptor& d, const std::string& where) {
  if (d.struct_size < sizeof(mrpb_planner_descriptor))
    throw Error(where + ": descriptor struct_size " + std::to_string(d.struct_size) +
                " is smaller than ABI 1.0's " + std::to_string(sizeof(mrpb_planner_descriptor)));
  if (d.abi_major != MRPB_PLANNER_ABI_MAJOR)
    throw Error(where + ": descriptor says ABI " + std::to_string(d.abi_major) + ", expected " +
                std::to_string(MRPB_PLANNER_ABI_MAJOR));
  if (d.id == nullptr) throw Error(where + ": descriptor's id is NULL");
  if (const std::string fn = nullFunction(d); !fn.empty())
    throw Error(where + " ('" + pluginText(d.id, 65) + "'): descriptor's " + fn + " is NULL");
}

}  // namespace

void PluginRegistry::loadFile(const std::filesystem::path& given) {
  if (!std::filesystem::exists(given)) throw Error(given.string() + ": plugin file not found");
  const std::filesystem::path file = std::filesystem::absolute(given).lexically_normal();
  auto lib = std::make_shared<PluginLibrary>(file);
  auto entry = reinterpret_cast<mrpb_planner_entry_fn>(lib->symbol(MRPB_PLANNER_ENTRY_NAME));
  if (entry == nullptr) {
    int other = otherAbiMajor(*lib);
    if (other >= 0)
      throw Error(file.string() + ": plugin built for planner ABI " + std::to_string(other) +
                  ", this mrpb speaks ABI " + std::to_string(MRPB_PLANNER_ABI_MAJOR) +
                  ": rebuild it against this mrpb's planner.h");
    throw Error(file.string() + ": not an mrpb planner plugin (no symbol " MRPB_PLANNER_ENTRY_NAME
                                ")");
  }
  std::vector<std::shared_ptr<PlannerType>> found;
  for (uint32_t i = 0;; ++i) {
    const mrpb_planner_descriptor* d = entry(i);
    if (d == nullptr) break;
    if (i == kMaxPlannersPerLibrary)
      throw Error(file.string() + ": " MRPB_PLANNER_ENTRY_NAME " returned more than " +
                  std::to_string(kMaxPlannersPerLibrary) +
                  " planners; it must return NULL past the last one");
    const std::string where = file.string() + ": planner " + std::to_string(i);
    checkDescriptor(*d, where);
    auto type = std::make_shared<PlannerType>(lib, d);
    for (const auto& p : found)
      if (p->id() == type->id())
        throw Error(where + ": duplicate planner id '" + p->id() + "' in the same library");
    for (const auto& p : planners_)
      if (p->id() == type->id())
        throw Error(where + ": duplicate planner id '" + p->id() + "', already offered by " +
                    p->libraryPath().string());
    found.push_back(std::move(type));
  }
  planners_.insert(planners_.end(), found.begin(), found.end());
}

void PluginRegistry::loadDirectories(const std::vector<std::filesystem::path>& dirs) {
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.starts_with("lib") && name.ends_with(".so"))
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // a deterministic order decides duplicate ids
    for (const auto& f : files) {
      try {
        loadFile(f);
      } catch (const Error& e) {
        problems_.emplace_back(e.what());
      }
    }
  }
}

std::shared_ptr<PlannerType> PluginRegistry::get(std::string_view id) const {
  for (const auto& p : planners_)
    if (p->id() == id) return p;
  std::vector<std::string> ids;
  for (const auto& p : planners_) ids.push_back(p->id());
  std::string known;
  for (const auto& i : ids) known += (known.empty() ? "" : ", ") + i;
  std::string hint = closestName(id, ids);
  throw Error("unknown planner '" + std::string(id) + "'" +
              (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
              " (known: " + (known.empty() ? "none found; set MRPB_PLUGIN_PATH" : known) + ")");
}

}  // namespace mrpb
