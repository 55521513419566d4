#include "mrpb/planner_instance.hpp"

#include <chrono>

#include "mrpb/error.hpp"
#include "planner_host.hpp"

namespace mrpb {

namespace {

// The most statistics an instance may declare; more are dropped with a warning.
constexpr uint32_t kMaxStats = 256;

}  // namespace

mrpb_log_level parseLogLevel(std::string_view name) {
  if (name == "debug") return MRPB_LOG_DEBUG;
  if (name == "info") return MRPB_LOG_INFO;
  if (name == "warning") return MRPB_LOG_WARNING;
  if (name == "error") return MRPB_LOG_ERROR;
  throw Error("log level '" + std::string(name) + "': expected debug, info, warning or error");
}

PlannerInstance::PlannerInstance(std::shared_ptr<PlannerType> type, const mrpb_robot& robot,
                                 EpisodeLabel label)
    : type_(std::move(type)) {
  if (label.key.empty()) label.key = type_->id();
  host_ = std::make_unique<PlannerHost>(std::move(label));
  planner_ = type_->descriptor().create(&type_->descriptor(), &robot, host_->host());
  if (planner_ == nullptr) throw Error("planner '" + type_->id() + "': create() returned NULL");
  for (const ParamInfo& p : type_->params()) values_[p.key] = p.defaultText();
  readStatNames();
}

void PlannerInstance::readStatNames() {
  stats_ = static_cast<const mrpb_stats_extension*>(
      type_->descriptor().get_extension(planner_, MRPB_EXT_STATS));
  if (stats_ == nullptr) return;
  if (stats_->struct_size < sizeof(mrpb_stats_extension) || stats_->count == nullptr ||
      stats_->get == nullptr) {
    host_->log(MRPB_LOG_WARNING,
               "the stats extension is smaller than ABI 1.0's or has a NULL function: ignored");
    stats_ = nullptr;
    return;
  }
  uint32_t n = stats_->count(planner_);
  if (n > kMaxStats) {
    const std::string note = "declares " + std::to_string(n) + " statistics; the first " +
                             std::to_string(kMaxStats) + " are kept";
    host_->log(MRPB_LOG_WARNING, note.c_str());
    n = kMaxStats;
  }
  for (uint32_t i = 0; i < n; ++i) {
    const char* name = nullptr;
    double value = 0.0;
    stats_->get(planner_, i, &name, &value);
    stat_names_.push_back(pluginText(name, 65));
  }
}

PlannerInstance::~PlannerInstance() { type_->descriptor().destroy(planner_); }

void PlannerInstance::setParam(std::string_view key, std::string_view text) {
  std::string choice;
  mrpb_param_value v = parseParamValue(type_->info(), key, text, choice);
  std::string k(key);
  mrpb_status s = type_->descriptor().set_param(planner_, k.c_str(), &v);
  if (s != MRPB_STATUS_OK)
    throw Error("planner '" + type_->id() + "' rejected parameter '" + k + "' = '" +
                std::string(text) + "': " + lastError());
  values_[k] = std::string(text);
}

mrpb_status PlannerInstance::reset(std::uint64_t seed) {
  host_->startEpisode(seed);
  return type_->descriptor().reset(planner_, seed);
}

mrpb_status PlannerInstance::setGlobalPath(std::span<const mrpb_pose2> path) {
  const mrpb_path_view view{sizeof(mrpb_path_view), static_cast<uint32_t>(path.size()),
                            path.empty() ? nullptr : path.data()};
  return type_->descriptor().set_global_path(planner_, &view);
}

mrpb_status PlannerInstance::plan(const mrpb_observation& obs, mrpb_command& cmd, double& seconds) {
  cmd = mrpb_command{sizeof(mrpb_command), {0.0, 0.0, 0.0}};
  auto t0 = std::chrono::steady_clock::now();
  mrpb_status s = type_->descriptor().plan(planner_, &obs, &cmd);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::string PlannerInstance::lastError() {
  return pluginText(type_->descriptor().last_error(planner_));
}

void PlannerInstance::readStats(std::vector<double>& values) {
  values.resize(stat_names_.size());
  for (uint32_t i = 0; i < stat_names_.size(); ++i) {
    const char* name = nullptr;
    stats_->get(planner_, i, &name, &values[i]);
  }
}

bool PlannerInstance::enableGeometry() {
  const auto* ext = static_cast<const mrpb_debug_geometry_extension*>(
      type_->descriptor().get_extension(planner_, MRPB_EXT_DEBUG_GEOMETRY));
  if (ext == nullptr) return false;
  if (ext->struct_size < sizeof(mrpb_debug_geometry_extension) || ext->enable == nullptr ||
      ext->geometry == nullptr) {
    host_->log(MRPB_LOG_WARNING,
               "the debug geometry extension is smaller than ABI 1.0's or has a NULL function: "
               "ignored");
    return false;
  }
  geometry_ = ext;
  geometry_->enable(planner_, 1);
  return true;
}

void PlannerInstance::readGeometry(std::vector<GeometryItem>& items) {
  items.clear();
  if (geometry_ == nullptr) return;
  if (copyGeometry(geometry_->geometry(planner_), items) || geometry_cut_logged_) return;
  geometry_cut_logged_ = true;
  host_->log(MRPB_LOG_WARNING,
             "debug geometry beyond the host's caps (64 items, 20000 points a call) or malformed: "
             "cut");
}

std::unique_ptr<PlannerInstance> createPlanner(
    const PlannerInfo& planner, const std::vector<std::pair<std::string, std::string>>& params,
    const mrpb_robot& robot, EpisodeLabel label) {
  PluginRegistry registry;
  registry.loadFile(planner.library);
  auto instance =
      std::make_unique<PlannerInstance>(registry.get(planner.id), robot, std::move(label));
  for (const auto& [k, v] : params) instance->setParam(k, v);
  return instance;
}

}  // namespace mrpb
