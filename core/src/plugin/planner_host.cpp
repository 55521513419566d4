#include "planner_host.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "mrpb/error.hpp"
#include "mrpb/plugin_loader.hpp"

namespace mrpb {

namespace {

std::atomic<int> g_log_threshold{-1};  // -1: not set, MRPB_PLUGIN_LOG or warning

int logThreshold() {
  int t = g_log_threshold.load();
  if (t >= 0) return t;
  const char* env = std::getenv("MRPB_PLUGIN_LOG");
  t = MRPB_LOG_WARNING;
  if (env != nullptr) {
    try {
      t = parseLogLevel(env);
    } catch (const Error&) {
    }
  }
  g_log_threshold = t;
  return t;
}

const PlannerHost& hostOf(const mrpb_host* host) {
  return *static_cast<const PlannerHost*>(host->host_data);
}

void logThroughHost(const mrpb_host* host, mrpb_log_level level, const char* message) {
  hostOf(host).log(level, message);
}

const mrpb_episode_info* currentEpisode(const mrpb_host* host) { return hostOf(host).episode(); }

double monotonicSeconds(const mrpb_host*) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr mrpb_host_log kLog{sizeof(mrpb_host_log), &logThroughHost};
constexpr mrpb_host_episode kEpisode{sizeof(mrpb_host_episode), &currentEpisode};
constexpr mrpb_host_clock kClock{sizeof(mrpb_host_clock), &monotonicSeconds};

const void* hostExtension(const mrpb_host*, const char* id) {
  if (id == nullptr) return nullptr;
  if (std::strcmp(id, MRPB_HOST_EXT_LOG) == 0) return &kLog;
  if (std::strcmp(id, MRPB_HOST_EXT_EPISODE) == 0) return &kEpisode;
  if (std::strcmp(id, MRPB_HOST_EXT_CLOCK) == 0) return &kClock;
  return nullptr;
}

}  // namespace

void setPluginLogLevel(mrpb_log_level level) { g_log_threshold = static_cast<int>(level); }

PlannerHost::PlannerHost(EpisodeLabel label)
    : label_(std::move(label)),
      info_{sizeof(mrpb_episode_info), 0, label_.key.c_str(), label_.scenario.c_str(),
            label_.test.c_str()},
      host_{sizeof(mrpb_host), this, &hostExtension} {}

void PlannerHost::log(mrpb_log_level level, const char* message) const {
  if (level < logThreshold()) return;
  static const char* names[] = {"debug", "info", "warning", "error"};
  const std::string text = pluginText(message);
  std::fprintf(stderr, "[%s] %s: %s\n", label_.key.c_str(), names[std::clamp<int>(level, 0, 3)],
               text.c_str());
}

}  // namespace mrpb
