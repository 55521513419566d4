// What the isolation tests read back: episodes by planner, the database's integrity, and which
// processes are still alive.
#pragma once

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "mrpb/sqlite_db.hpp"
#include "mrpb/suite.hpp"
#include "test_scenes.hpp"

namespace mrpb::testing {

inline const std::filesystem::path kHostilePlugins = MRPB_HOSTILE_PLUGIN_DIR;
inline const std::filesystem::path kTestPlugins = MRPB_TEST_PLUGIN_DIR;
inline const std::filesystem::path kPlugins = MRPB_PLUGIN_BUILD_DIR;

// A suite of `planners` on one corridor test, into dir/results.db, quiet.
inline SuiteDef corridorSuite(const std::filesystem::path& dir, std::vector<PlannerConfig> planners,
                              std::vector<std::filesystem::path> plugin_files = {}) {
  SuiteDef def;
  def.scenarios = {writeCorridorScenario(dir, 1)};
  def.db = dir / "results.db";
  def.progress = false;
  def.planners = std::move(planners);
  def.plugin_files = std::move(plugin_files);
  return def;
}

struct EpisodeRow {
  std::string outcome, detail, log;
  int stat_count = 0;
};

inline std::map<std::string, EpisodeRow> episodeRows(const std::filesystem::path& db) {
  std::map<std::string, EpisodeRow> out;
  SqliteDb h(db, SqliteDb::Mode::kReadOnly);
  SqliteStatement s =
      h.prepare("SELECT planner_id, outcome, detail, log, stat_names_json FROM episodes");
  while (s.step())
    out[s.text(0)] = {s.text(1), s.text(2), s.text(3),
                      static_cast<int>(nlohmann::json::parse(s.text(4)).size())};
  return out;
}

inline std::string integrityCheck(const std::filesystem::path& db) {
  try {
    SqliteDb h(db, SqliteDb::Mode::kReadOnly);
    SqliteStatement s = h.prepare("PRAGMA integrity_check");
    return s.step() ? s.text(0) : "cannot read";
  } catch (const SqliteError&) {
    return "cannot read";
  }
}

// Processes whose parent is `parent` (zombies included).
inline std::vector<pid_t> childrenOf(pid_t parent) {
  std::vector<pid_t> out;
  DIR* proc = opendir("/proc");
  while (const dirent* e = proc != nullptr ? readdir(proc) : nullptr) {
    const pid_t pid = std::atoi(e->d_name);
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const std::size_t close = text.rfind(')');
    char state = 0;
    int ppid = 0;
    if (close != std::string::npos &&
        std::sscanf(text.c_str() + close + 1, " %c %d", &state, &ppid) == 2 && ppid == parent)
      out.push_back(pid);
  }
  if (proc != nullptr) closedir(proc);
  return out;
}

// Alive and not a zombie, given a moment to be reaped after a SIGKILL.
inline bool alive(pid_t pid) {
  for (int i = 0; i < 50; ++i) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const std::size_t close = text.rfind(')');
    if (close == std::string::npos || text[close + 2] == 'Z') return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

inline std::vector<pid_t> pidsIn(const std::filesystem::path& file) {
  std::vector<pid_t> out;
  std::ifstream in(file);
  for (int pid; in >> pid;) out.push_back(pid);
  return out;
}

}  // namespace mrpb::testing
