#include "mrpb/planner_instance.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mrpb/error.hpp"

namespace mrpb {

namespace {

// Plugins log through the host; warnings and errors reach stderr, the rest is dropped so that
// suites stay quiet (MRPB_PLUGIN_LOG=debug shows everything).
void hostLog(void* context, mrpb_log_level level, const char* message) {
  static const int threshold = [] {
    const char* env = std::getenv("MRPB_PLUGIN_LOG");
    if (env == nullptr) return static_cast<int>(MRPB_LOG_WARNING);
    if (std::strcmp(env, "debug") == 0) return static_cast<int>(MRPB_LOG_DEBUG);
    if (std::strcmp(env, "info") == 0) return static_cast<int>(MRPB_LOG_INFO);
    return static_cast<int>(MRPB_LOG_WARNING);
  }();
  if (static_cast<int>(level) < threshold) return;
  static const char* names[] = {"debug", "info", "warning", "error"};
  std::fprintf(stderr, "[%s] %s: %s\n", static_cast<const char*>(context),
               names[std::min<int>(level, 3)], message != nullptr ? message : "");
}

}  // namespace

PlannerInstance::PlannerInstance(std::shared_ptr<PlannerType> type, const mrpb_robot& robot)
    : type_(std::move(type)) {
  const mrpb_host host{sizeof(mrpb_host), const_cast<char*>(type_->id().c_str()), &hostLog};
  planner_ = type_->descriptor().create(&type_->descriptor(), &robot, &host);
  if (planner_ == nullptr) throw Error("planner '" + type_->id() + "': create() failed");
  for (const ParamInfo& p : type_->params()) values_[p.key] = p.defaultText();
  stats_ = static_cast<const mrpb_stats_extension*>(
      type_->descriptor().get_extension(planner_, MRPB_EXT_STATS));
  if (stats_ != nullptr && stats_->struct_size >= sizeof(mrpb_stats_extension)) {
    uint32_t n = stats_->count(planner_);
    for (uint32_t i = 0; i < n; ++i) {
      const char* name = nullptr;
      double value = 0.0;
      stats_->get(planner_, i, &name, &value);
      stat_names_.emplace_back(name != nullptr ? name : "");
    }
  } else {
    stats_ = nullptr;
  }
}

PlannerInstance::~PlannerInstance() { type_->descriptor().destroy(planner_); }

void PlannerInstance::setParam(std::string_view key, std::string_view text) {
  std::string choice;
  mrpb_param_value v = parseParamValue(*type_, key, text, choice);
  std::string k(key);
  mrpb_status s = type_->descriptor().set_param(planner_, k.c_str(), &v);
  if (s != MRPB_STATUS_OK)
    throw Error("planner '" + type_->id() + "' rejected parameter '" + k + "' = '" +
                std::string(text) + "': " + lastError());
  values_[k] = std::string(text);
}

mrpb_status PlannerInstance::reset(std::uint64_t seed) {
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
  const char* e = type_->descriptor().last_error(planner_);
  return e != nullptr ? e : "";
}

void PlannerInstance::readStats(std::vector<double>& values) {
  values.resize(stat_names_.size());
  for (uint32_t i = 0; i < stat_names_.size(); ++i) {
    const char* name = nullptr;
    stats_->get(planner_, i, &name, &values[i]);
  }
}

}  // namespace mrpb
