#include "mrpb/sandbox.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "mrpb/child_processes.hpp"
#include "mrpb/error.hpp"

namespace mrpb {
namespace {

bool processAlive(pid_t pid) { return kill(pid, 0) == 0; }

// A process this test started and that may be a zombie for a moment after SIGKILL.
bool stillRunning(pid_t pid) {
  for (int i = 0; i < 50 && processAlive(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return processAlive(pid);
}

TEST(Sandbox, ReturnsTheReportAndTheFramesInOrder) {
  const SandboxOutcome out = runSandboxed({}, [](SandboxChannel& ch) {
    ch.send("one");
    ch.send(std::string(100000, 'x'));  // larger than a pipe's buffer
    return std::string("done");
  });
  ASSERT_EQ(out.end, SandboxEnd::kReported);
  EXPECT_EQ(out.report, "done");
  ASSERT_EQ(out.frames.size(), 2u);
  EXPECT_EQ(out.frames[0], "one");
  EXPECT_EQ(out.frames[1].size(), 100000u);
}

TEST(Sandbox, AnExceptionEndsItWithItsMessage) {
  const SandboxOutcome out =
      runSandboxed({}, [](SandboxChannel&) -> std::string { throw Error("bad scenario"); });
  EXPECT_EQ(out.end, SandboxEnd::kError);
  EXPECT_EQ(out.message, "bad scenario");
}

TEST(Sandbox, ASegfaultIsASignalNamedInTheDescription) {
  const SandboxOutcome out = runSandboxed({}, [](SandboxChannel&) -> std::string {
    raise(SIGSEGV);
    return "unreachable";
  });
  EXPECT_EQ(out.end, SandboxEnd::kSignaled);
  EXPECT_EQ(out.status, SIGSEGV);
  EXPECT_NE(out.describe({}).find("SIGSEGV"), std::string::npos) << out.describe({});
}

TEST(Sandbox, ExitingBeforeTheBodyReturnsSaysSo) {
  const SandboxOutcome out = runSandboxed({}, [](SandboxChannel&) -> std::string { exit(0); });
  EXPECT_EQ(out.end, SandboxEnd::kExitedWithoutReport);
  EXPECT_EQ(out.describe({}), "the worker exited with status 0 before reporting");
}

TEST(Sandbox, AHangIsKilledAtTheWallLimit) {
  SandboxDef def;
  def.wall_limit = 0.3;
  const auto t0 = std::chrono::steady_clock::now();
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) -> std::string {
    for (;;) pause();
  });
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(out.end, SandboxEnd::kWallLimit);
  EXPECT_LT(took, 3.0);
}

// The grandchild keeps both pipes open; the sandbox must end with its child, and kill it.
TEST(Sandbox, AForkedDescendantNeitherBlocksNorOutlivesIt) {
  for (const bool own_session : {false, true}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SandboxOutcome out = runSandboxed({}, [own_session](SandboxChannel& ch) {
      const pid_t pid = fork();
      if (pid == 0) {
        if (own_session) setsid();  // leaves the process group
        sleep(60);
        _exit(0);
      }
      ch.send(std::to_string(pid));
      return std::string("ok");
    });
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(out.end, SandboxEnd::kReported) << own_session;
    EXPECT_LT(took, 5.0);
    ASSERT_EQ(out.frames.size(), 1u);
    EXPECT_FALSE(stillRunning(std::stoi(out.frames[0]))) << "own session: " << own_session;
  }
}

// Both ways of listing this process's children find a child while it lives, and not after it is
// reaped (the task lists are where the kernel keeps them, as Debian's does).
TEST(ChildProcesses, BothListsFindALiveChildAndForgetAReapedOne) {
  const pid_t pid = fork();
  if (pid == 0) {
    pause();
    _exit(0);
  }
  ASSERT_GT(pid, 0);
  const auto has = [pid](const std::vector<pid_t>& pids) {
    return std::find(pids.begin(), pids.end(), pid) != pids.end();
  };
  const auto listed = childProcessesFromTaskLists();
  ASSERT_TRUE(listed.has_value()) << "this kernel keeps no /proc/self/task/*/children lists";
  EXPECT_TRUE(has(*listed));
  EXPECT_TRUE(has(childProcessesFromStatFiles()));
  EXPECT_TRUE(has(childProcesses()));
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  EXPECT_FALSE(has(*childProcessesFromTaskLists()));
  EXPECT_FALSE(has(childProcessesFromStatFiles()));
}

TEST(Sandbox, TheChildInheritsNoDescriptorOfTheParent) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("mrpb_sandbox_fd_" + std::to_string(getpid()));
  const int fd = open(file.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);  // no O_CLOEXEC
  ASSERT_GE(fd, 0);
  const SandboxOutcome out = runSandboxed({}, [](SandboxChannel&) {
    int written = 0;
    for (int f = 4; f < 1024; ++f) written += ::write(f, "scribble", 8) == 8 ? 1 : 0;
    return std::to_string(written);
  });
  close(fd);
  ASSERT_EQ(out.end, SandboxEnd::kReported);
  EXPECT_EQ(out.report, "0");
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
  std::filesystem::remove(file);
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(Sandbox, ACrashAtTheMemoryLimitIsOutOfMemory) {
  SandboxDef def;
  def.memory_limit = 256ull * 1024 * 1024;
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) -> std::string {
    for (;;) {  // what a C plugin that does not check malloc does
      auto* p = static_cast<char*>(std::malloc(16 << 20));
      std::memset(p, 1, 16 << 20);
    }
  });
  EXPECT_EQ(out.end, SandboxEnd::kOutOfMemory) << out.describe(def);
  EXPECT_GE(out.peak_memory, def.memory_limit / 10 * 9);
}

TEST(Sandbox, BadAllocAtTheMemoryLimitIsOutOfMemory) {
  SandboxDef def;
  def.memory_limit = 256ull * 1024 * 1024;
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) {
    std::vector<std::vector<char>> hog;
    for (;;) hog.emplace_back(16 << 20, 'x');
    return std::string();
  });
  EXPECT_EQ(out.end, SandboxEnd::kOutOfMemory) << out.describe(def);
}
#endif

// The flags of the [heap] mappings in /proc/self/smaps ("hg": advised for huge pages; the advice
// splits the heap into several).
std::string heapFlags() {
  std::FILE* f = std::fopen("/proc/self/smaps", "r");
  if (f == nullptr) return "no smaps";
  char line[512];
  bool in_heap = false;
  std::string flags;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    const std::string l(line);
    const bool mapping = l.substr(0, l.find(' ')).find('-') != std::string::npos;  // "a-b rw-p"
    if (mapping) in_heap = l.find("[heap]") != std::string::npos;
    if (in_heap && l.rfind("VmFlags:", 0) == 0) flags += l;
  }
  std::fclose(f);
  return flags.empty() ? "no [heap]" : flags;
}

TEST(Sandbox, TheWorkersHeapIsAdvisedForHugePages) {
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled"))
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  const SandboxOutcome out = runSandboxed({}, [](SandboxChannel&) { return heapFlags(); });
  ASSERT_EQ(out.end, SandboxEnd::kReported) << out.describe({});
  EXPECT_NE(out.report.find(" hg"), std::string::npos) << out.report;
  EXPECT_EQ(heapFlags().find(" hg"), std::string::npos) << "the parent's heap stays as it was";
}

TEST(Sandbox, ASmallMemoryLimitKeepsTheHeapAsItIs) {
  SandboxDef def;
  def.memory_limit = 256ull * 1024 * 1024;
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) { return heapFlags(); });
  ASSERT_EQ(out.end, SandboxEnd::kReported) << out.describe(def);
  EXPECT_EQ(out.report.find(" hg"), std::string::npos) << out.report;
}

TEST(Sandbox, BusyLoopingPastTheCpuLimitIsCaught) {
  SandboxDef def;
  def.cpu_limit = 1.0;
  def.wall_limit = 30.0;
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) -> std::string {
    std::atomic<unsigned long> spins{0};
    for (;;) spins.fetch_add(1, std::memory_order_relaxed);
  });
  EXPECT_EQ(out.end, SandboxEnd::kCpuLimit) << out.describe(def);
  EXPECT_LT(out.wall_time, 15.0);
}

TEST(Sandbox, ATooLargeReportIsRefused) {
  SandboxDef def;
  def.max_report = 1 << 20;
  const SandboxOutcome out =
      runSandboxed(def, [](SandboxChannel&) { return std::string(4 << 20, 'x'); });
  EXPECT_EQ(out.end, SandboxEnd::kReportTooLarge);
}

TEST(Sandbox, StdoutAndStderrAreCapturedUpToTheCap) {
  SandboxDef def;
  def.max_log = 1024;
  const SandboxOutcome out = runSandboxed(def, [](SandboxChannel&) {
    std::printf("to stdout\n");
    std::fflush(stdout);
    for (int i = 0; i < 1000; ++i) std::fprintf(stderr, "line %d of noise\n", i);
    return std::string("ok");
  });
  ASSERT_EQ(out.end, SandboxEnd::kReported);
  EXPECT_EQ(out.log.rfind("to stdout\n", 0), 0u);
  EXPECT_EQ(out.log.size(), 1024u);
  EXPECT_GT(out.log_dropped, 10000u);
}

TEST(Sandbox, ManyRunAtOnceAndEachEndsOnItsOwn) {
  SandboxSet set;
  std::vector<int> ids;
  for (int i = 0; i < 4; ++i)
    ids.push_back(set.start({}, [i](SandboxChannel&) {
      if (i == 2) raise(SIGKILL);
      return std::to_string(i);
    }));
  std::vector<SandboxOutcome> outs(4);
  for (int got = 0; got < 4;)
    for (auto& [id, out] : set.wait(100)) outs[static_cast<std::size_t>(id - ids[0])] = out, ++got;
  for (int i = 0; i < 4; ++i) {
    if (i == 2) {
      EXPECT_EQ(outs[2].end, SandboxEnd::kSignaled);
      continue;
    }
    EXPECT_EQ(outs[static_cast<std::size_t>(i)].end, SandboxEnd::kReported);
    EXPECT_EQ(outs[static_cast<std::size_t>(i)].report, std::to_string(i));
  }
}

TEST(Sandbox, MemorySizesParseWithUnits) {
  EXPECT_EQ(parseMemorySize("512M", "--memory-limit"), 512ull << 20);
  EXPECT_EQ(parseMemorySize("2.5G", "--memory-limit"), 5ull << 29);
  EXPECT_EQ(parseMemorySize("none", "--memory-limit"), 0u);
  EXPECT_EQ(parseMemorySize("0", "--memory-limit"), 0u);
  for (const char* bad : {"", "-1G", "12Q", "nanG", "100", "1e30"})
    EXPECT_THROW(parseMemorySize(bad, "--memory-limit"), Error) << bad;
}

}  // namespace
}  // namespace mrpb
