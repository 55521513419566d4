// Running untrusted plugin code in a child process: its own process group, no inherited file
// descriptors but its report pipe and a captured stdout/stderr, and limits on wall-clock time,
// CPU time, address space and how much it may send back. The parent never waits on a pipe the
// child (or anything it forks) can keep open: a sandbox ends when its process is reaped, and
// then its whole process group and every orphan it left behind are killed.
// docs/isolation.md describes the model and what a plugin can still do.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mrpb {

struct SandboxDef {
  double wall_limit = 600.0;                   // s of wall clock; 0 = none
  double cpu_limit = 600.0;                    // s of CPU time (RLIMIT_CPU); 0 = none
  std::uint64_t memory_limit = 0;              // bytes of address space (RLIMIT_AS); 0 = none
  std::size_t max_report = 64u * 1024 * 1024;  // bytes the child may send back
  std::size_t max_log = 64u * 1024;            // bytes of its stdout and stderr kept
};

// How a sandbox ended.
enum class SandboxEnd {
  kReported,             // the body returned and its report arrived
  kError,                // the body threw an exception; `message` has its text
  kOutOfMemory,          // it ran out of its memory limit
  kSignaled,             // it died of a signal
  kExitedWithoutReport,  // it exited (e.g. exit() in a plugin) before the body returned
  kWallLimit,            // killed at the wall-clock limit
  kCpuLimit,             // killed at the CPU-time limit
  kReportTooLarge,       // killed for sending more than max_report bytes
};

struct SandboxOutcome {
  SandboxEnd end = SandboxEnd::kExitedWithoutReport;
  int status = 0;                   // exit status, or the signal number for kSignaled
  std::string report;               // the body's return value, for kReported
  std::vector<std::string> frames;  // what the body sent on the way, in order
  std::string message;              // the exception's text, for kError and kOutOfMemory
  std::string log;                  // its stdout and stderr, the first max_log bytes
  std::size_t log_dropped = 0;      // bytes of log past max_log
  std::uint64_t peak_memory = 0;    // bytes of address space, the highest seen
  double wall_time = 0.0;           // s from start to reaping

  // One sentence for a failed sandbox, e.g. "the worker died of signal SIGSEGV
  // (Segmentation fault) before reporting" or "the worker exited with status 0 before
  // reporting"; `who` names the process.
  std::string describe(const SandboxDef& def, std::string_view who = "the worker") const;
};

// What a body sees of its parent: frames sent on the way (e.g. the rows of a partial log).
class SandboxChannel {
 public:
  explicit SandboxChannel(int fd) : fd_(fd) {}
  // Blocks until the frame is in the pipe. Not thread-safe.
  void send(std::string_view frame);
  // The report, sent before the body returns (e.g. before a planner's destroy(), which may
  // crash); the body's return value is then not sent.
  void sendReport(std::string_view report);
  // Ends the sandbox as kError (or kOutOfMemory); what a body's uncaught exception does.
  void sendFailure(std::string_view message, bool out_of_memory);

  bool reported() const { return reported_; }

 private:
  void write(char kind, std::string_view bytes);
  int fd_;
  bool reported_ = false;
};

// The body runs in the child; its return value is the report. It must not return to the
// parent's code: the child ends with _exit after it.
using SandboxBody = std::function<std::string(SandboxChannel&)>;

// Many sandboxes at once, as a suite runs them. Single-threaded: start and wait from one thread.
// While a set is alive this process is a child subreaper (PR_SET_CHILD_SUBREAPER) and kills any
// child that is not one of its sandboxes: those are what plugins forked and left behind.
// SIGINT and SIGTERM kill every sandbox, then end the process as they would have.
class SandboxSet {
 public:
  SandboxSet();
  ~SandboxSet();  // kills what still runs
  SandboxSet(const SandboxSet&) = delete;
  SandboxSet& operator=(const SandboxSet&) = delete;

  // Forks a child that runs `body`; returns its id. Throws mrpb::Error if fork() fails.
  int start(const SandboxDef& def, const SandboxBody& body);
  std::size_t running() const;
  // Waits up to timeout_ms for output or an end; returns the ids of the sandboxes that ended,
  // with their outcomes. Enforces every limit.
  std::vector<std::pair<int, SandboxOutcome>> wait(int timeout_ms);

 private:
  struct Child;
  void service(Child& c);
  void sweepStrays();
  std::vector<std::unique_ptr<Child>> children_;
  int next_id_ = 0;
  struct Saved;  // what this process had before: subreaper flag, SIGINT and SIGTERM actions
  std::unique_ptr<Saved> saved_;
};

// Runs one body in a sandbox and waits for it.
SandboxOutcome runSandboxed(const SandboxDef& def, const SandboxBody& body);

// The default memory limit of a worker when `jobs` run at once: 80 % of physical memory shared
// between them, at most 16 GiB each. 0 when the build cannot limit address space (ASan).
std::uint64_t defaultMemoryLimit(int jobs);

// Parses "512M", "8G", "2.5G", "1000000" (bytes), "0" or "none" (no limit). Throws mrpb::Error.
std::uint64_t parseMemorySize(std::string_view text, std::string_view option);

}  // namespace mrpb
