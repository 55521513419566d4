#include "mrpb/child_processes.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace mrpb {
namespace {

// Appends the pids in `text` (a space-separated list) to `out`.
void appendPids(std::string_view text, std::vector<pid_t>& out) {
  const char* at = text.data();
  const char* end = at + text.size();
  while (at < end) {
    pid_t pid = 0;
    const auto [next, ec] = std::from_chars(at, end, pid);
    if (ec == std::errc()) out.push_back(pid);
    at = next + 1;
  }
}

// A small /proc file whole; nullopt when it cannot be opened.
std::optional<std::string> readProcFile(const char* path) {
  const int fd = open(path, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fd, buf, sizeof(buf))) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  close(fd);
  return text;
}

}  // namespace

std::optional<std::vector<pid_t>> childProcessesFromTaskLists() {
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) return std::nullopt;
  std::vector<pid_t> pids;
  bool listed = false;
  while (const dirent* e = readdir(tasks)) {
    if (e->d_name[0] == '.') continue;
    const std::string path = std::string("/proc/self/task/") + e->d_name + "/children";
    const auto children = readProcFile(path.c_str());
    if (!children) continue;
    listed = true;
    appendPids(*children, pids);
  }
  closedir(tasks);
  if (!listed) return std::nullopt;
  return pids;
}

std::vector<pid_t> childProcessesFromStatFiles() {
  std::vector<pid_t> pids;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return pids;
  const pid_t self = getpid();
  while (const dirent* e = readdir(proc)) {
    pid_t pid = 0;
    const char* name = e->d_name;
    const auto [end, ec] = std::from_chars(name, name + std::strlen(name), pid);
    if (ec != std::errc() || *end != '\0') continue;
    char path[64];
    std::snprintf(path, sizeof(path), "/proc/%d/stat", pid);
    const std::string stat = readProcFile(path).value_or("");
    const std::size_t after_name = stat.rfind(')');  // the name itself may hold ") "
    int ppid = 0;
    char state = 0;
    if (after_name == std::string::npos ||
        std::sscanf(stat.c_str() + after_name + 1, " %c %d", &state, &ppid) != 2)
      continue;
    if (ppid == self) pids.push_back(pid);
  }
  closedir(proc);
  return pids;
}

std::vector<pid_t> childProcesses() {
  auto listed = childProcessesFromTaskLists();
  return listed ? std::move(*listed) : childProcessesFromStatFiles();
}

}  // namespace mrpb
