#include "mrpb/sandbox.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <new>

#include "mrpb/child_processes.hpp"
#include "mrpb/error.hpp"

namespace mrpb {

namespace {

using Clock = std::chrono::steady_clock;

// The child's report pipe is always this descriptor; every other one above stderr is closed.
constexpr int kReportFd = 3;

// Frame kinds on the report pipe: a 1-byte kind, a 4-byte length, the bytes.
constexpr char kFrame = 'F', kReport = 'R', kThrew = 'X', kNoMemory = 'M';

[[noreturn]] void fail(const std::string& what) {
  throw Error("sandbox: " + what + ": " + std::strerror(errno));
}

// ---- the child's side ------------------------------------------------------------------------

// Written by the child's fatal-signal handler, read by the parent after reaping: the peak of
// address space when it died, which tells an allocation failure from any other crash.
struct SharedPeak {
  std::atomic<std::uint64_t> bytes{0};
};

SharedPeak* g_child_peak = nullptr;

// Async-signal-safe: VmPeak from /proc/self/status, in bytes.
std::uint64_t readVmPeak(const char* status_file) {
  char buf[4096];
  const int fd = open(status_file, O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const ssize_t n = read(fd, buf, sizeof(buf) - 1);
  close(fd);
  if (n <= 0) return 0;
  buf[n] = '\0';
  const char* p = std::strstr(buf, "VmPeak:");
  if (p == nullptr) return 0;
  p += 7;
  while (*p == ' ' || *p == '\t') ++p;
  std::uint64_t kb = 0;
  for (; *p >= '0' && *p <= '9'; ++p) kb = kb * 10 + static_cast<std::uint64_t>(*p - '0');
  return kb * 1024;
}

void onFatalSignal(int sig) {
  if (g_child_peak != nullptr) g_child_peak->bytes = readVmPeak("/proc/self/status");
  signal(sig, SIG_DFL);
  raise(sig);
}

void installFatalHandlers() {
  static char alt_stack[64 * 1024];  // a stack overflow must still reach the handler
  stack_t ss{};
  ss.ss_sp = alt_stack;
  ss.ss_size = sizeof(alt_stack);
  sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = onFatalSignal;
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) sigaction(sig, &sa, nullptr);
}

void setLimit(int resource, rlim_t soft, rlim_t hard) {
  const rlimit r{soft, hard};
  setrlimit(resource, &r);
}

// A worker is a fresh fork, so every first touch of its arrays (maps, costmaps, potentials: tens
// of MB an episode) is a page fault, about 5 us each on a VM. Backed by 2 MB transparent huge
// pages they are 512 x fewer. glibc's main heap grows in place from its end, and the kernel
// advises a region, not future growth, so the heap is grown once by kHugeHeap here (one brk,
// by the top pad; untouched, so it costs no memory), advised, and kept from shrinking back.
// Where THP is off or the limits refuse the growth, nothing changes but the speed.
constexpr std::size_t kHugeHeap = std::size_t{256} << 20;

bool mayGrowHeap(const SandboxDef& def) {
  return def.memory_limit == 0 || def.memory_limit >= 4 * kHugeHeap;
}

void adviseHugePages(const SandboxDef& def) {
  constexpr std::size_t kChunk = std::size_t{16} << 20;  // below glibc's largest mmap threshold
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (!mayGrowHeap(def)) return;
  mallopt(M_MMAP_THRESHOLD, 2 * kChunk);
  mallopt(M_TRIM_THRESHOLD, 2 * kHugeHeap);
  mallopt(M_TOP_PAD, kHugeHeap);
  // Larger than any chunk the fork left free (a few hundred kB in all), so glibc grows the heap
  // for it, by the top pad, and the chunk starts at the old top. (Asking glibc how much is free
  // would walk every free chunk: each a first touch of a parent page, dear on a VM.)
  void* chunk = std::malloc(kChunk);
  const auto lo = reinterpret_cast<std::uintptr_t>(chunk);
  const auto hi = reinterpret_cast<std::uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, 128 * 1024);  // glibc's default: later growth needs no padding
  // The chunk comes from the heap's end only if the growth went where glibc expected it.
  const bool grown = chunk != nullptr && hi > lo && hi - lo >= kHugeHeap;
  // Advised from the first whole 2 MB block above the chunk and the new top's header, which
  // glibc wrote before the advice: a block with a page in it can only fault in 4 kB pages.
  const std::uintptr_t a = (lo + kChunk + 32 + kHuge - 1) & ~(kHuge - 1), b = hi & ~(kHuge - 1);
  if (!grown || b <= a) {
    std::free(chunk);
    return;
  }
  madvise(reinterpret_cast<void*>(a), b - a, MADV_HUGEPAGE);
  // Below `a` lie the end of the parent's heap, whose pages the fork mapped, and that header.
  // The chunk is grown to end at `a` (glibc's chunk header is 16 bytes before `lo`; the top
  // follows it) and kept, untouched, so that the heap continues from there: the worker's
  // allocations no longer fault in 4 kB pages, hundreds an episode. Should glibc place the end
  // elsewhere, only the speed differs.
  void* kept = std::realloc(chunk, a - lo + 8);
  if (kept == nullptr) std::free(chunk);
}

// Before a fork: the child's first large malloc would merge glibc's fast bins and sort its
// unsorted chunks, writing to parent pages that the fork has made copy-on-write (about 0.7 ms
// of page copies a worker on a VM). A request above glibc's largest mmap threshold does that
// work here, where the pages are the parent's own, and comes from mmap (so it changes no
// threshold and touches no page). ASan's allocator has no such bins, and would poison 8 MB of
// shadow for the request.
void settleHeapForFork(const SandboxDef& def) {
#if !defined(__SANITIZE_ADDRESS__)
  if (!mayGrowHeap(def)) return;
  void* volatile settle = std::malloc(std::size_t{64} << 20);  // volatile: kept, not elided
  std::free(settle);
#else
  (void)def;
#endif
}

// Everything between fork() and the body: no descriptor of the parent survives but stdin
// (/dev/null), stdout and stderr (the log pipe) and the report pipe.
void enterChild(const SandboxDef& def, int report_fd, int log_fd) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD}) sigaction(sig, &dfl, nullptr);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);

  const int null_fd = open("/dev/null", O_RDONLY);
  dup2(null_fd, STDIN_FILENO);
  dup2(log_fd, STDOUT_FILENO);
  dup2(log_fd, STDERR_FILENO);
  dup2(report_fd, kReportFd);
  close_range(kReportFd + 1, ~0U, 0);

#if !defined(__SANITIZE_ADDRESS__)  // ASan reserves terabytes of address space for its shadow
  if (def.memory_limit > 0) setLimit(RLIMIT_AS, def.memory_limit, def.memory_limit);
#endif
  if (def.cpu_limit > 0) {
    const auto s = static_cast<rlim_t>(std::ceil(def.cpu_limit));
    setLimit(RLIMIT_CPU, s, s + 5);  // SIGXCPU at the soft limit, SIGKILL past the hard one
  }
  setLimit(RLIMIT_CORE, 0, 0);
  installFatalHandlers();
  adviseHugePages(def);
}

[[noreturn]] void childMain(const SandboxDef& def, const SandboxBody& body, int report_fd,
                            int log_fd) {
  enterChild(def, report_fd, log_fd);
  SandboxChannel channel(kReportFd);
  int code = 0;
  try {
    const std::string report = body(channel);
    if (!channel.reported()) channel.sendReport(report);
  } catch (const std::bad_alloc& e) {
    channel.sendFailure(e.what(), true);
    code = 3;
  } catch (const std::exception& e) {
    channel.sendFailure(e.what(), false);
    code = 3;
  } catch (...) {
    channel.sendFailure("an exception of unknown type", false);
    code = 3;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(code);
}

// ---- the parent's side ---------------------------------------------------------------------

void setNonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::string signalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  const char* text = strsignal(sig);
  return std::string(abbrev != nullptr ? "SIG" + std::string(abbrev) : std::to_string(sig)) + " (" +
         (text != nullptr ? text : "?") + ")";
}

std::string sizeText(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return buf;
}

std::string secondsText(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g s", s);
  return buf;
}

// SIGINT and SIGTERM while sandboxes run: remembered, acted on by the next wait().
std::atomic<int> g_interrupt{0};
void onInterrupt(int sig) { g_interrupt = sig; }

}  // namespace

void SandboxChannel::write(char kind, std::string_view bytes) {
  char header[5] = {kind, 0, 0, 0, 0};
  const auto n = static_cast<std::uint32_t>(std::min<std::size_t>(bytes.size(), UINT32_MAX));
  std::memcpy(header + 1, &n, 4);
  auto put = [this](const char* p, std::size_t len) {
    while (len > 0) {
      const ssize_t w = ::write(fd_, p, len);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) _exit(4);  // the parent is gone
      p += w;
      len -= static_cast<std::size_t>(w);
    }
  };
  put(header, sizeof(header));
  put(bytes.data(), n);
}

void SandboxChannel::send(std::string_view frame) { write(kFrame, frame); }
void SandboxChannel::sendReport(std::string_view report) {
  write(kReport, report);
  reported_ = true;
}
void SandboxChannel::sendFailure(std::string_view message, bool out_of_memory) {
  write(out_of_memory ? kNoMemory : kThrew, message);
}

struct SandboxSet::Child {
  int id = 0;
  SandboxDef def;
  pid_t pid = -1;
  int report_fd = -1, log_fd = -1;
  Clock::time_point started;
  std::string inbox;  // report-pipe bytes not yet split into frames
  std::size_t received = 0;
  bool got_report = false, killed = false;
  SandboxEnd killed_for = SandboxEnd::kWallLimit;
  SharedPeak* peak = nullptr;  // shared page
  SandboxOutcome out;
};

struct SandboxSet::Saved {
  int subreaper = 0;
  struct sigaction on_int {};
  struct sigaction on_term {};
};

SandboxSet::SandboxSet() : saved_(std::make_unique<Saved>()) {
  prctl(PR_GET_CHILD_SUBREAPER, &saved_->subreaper);
  prctl(PR_SET_CHILD_SUBREAPER, 1);
  struct sigaction sa {};
  sa.sa_handler = onInterrupt;
  sigaction(SIGINT, &sa, &saved_->on_int);
  sigaction(SIGTERM, &sa, &saved_->on_term);
}

SandboxSet::~SandboxSet() {
  for (auto& c : children_) {
    kill(-c->pid, SIGKILL);
    kill(c->pid, SIGKILL);
    waitpid(c->pid, nullptr, 0);
    close(c->report_fd);
    close(c->log_fd);
    munmap(c->peak, sizeof(SharedPeak));
  }
  sweepStrays();
  sigaction(SIGINT, &saved_->on_int, nullptr);
  sigaction(SIGTERM, &saved_->on_term, nullptr);
  prctl(PR_SET_CHILD_SUBREAPER, saved_->subreaper);
}

int SandboxSet::start(const SandboxDef& def, const SandboxBody& body) {
  int report[2], log[2];
  if (pipe2(report, O_CLOEXEC) != 0) fail("pipe() failed");
  if (pipe2(log, O_CLOEXEC) != 0) fail("pipe() failed");
  void* page =
      mmap(nullptr, sizeof(SharedPeak), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) fail("mmap() failed");
  auto* peak = new (page) SharedPeak;
  std::fflush(nullptr);  // the child must not flush the parent's buffers again
  settleHeapForFork(def);
  const pid_t pid = fork();
  if (pid < 0) fail("fork() failed");
  if (pid == 0) {
    g_child_peak = peak;
    childMain(def, body, report[1], log[1]);
  }
  setpgid(pid, pid);  // also here, so that a kill of the group right away cannot miss it
  close(report[1]);
  close(log[1]);
  setNonBlocking(report[0]);
  setNonBlocking(log[0]);
  auto c = std::make_unique<Child>();
  c->id = next_id_++;
  c->def = def;
  c->pid = pid;
  c->report_fd = report[0];
  c->log_fd = log[0];
  c->started = Clock::now();
  c->peak = peak;
  children_.push_back(std::move(c));
  return children_.back()->id;
}

std::size_t SandboxSet::running() const { return children_.size(); }

namespace {

// Appends what the pipe holds now; false at end of file or error.
bool readAvailable(int fd, const std::function<void(const char*, std::size_t)>& sink) {
  char buf[65536];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof(buf));
    if (n > 0) {
      sink(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return n < 0 && errno == EAGAIN;
  }
}

}  // namespace

void SandboxSet::service(Child& c) {
  readAvailable(c.log_fd, [&](const char* p, std::size_t n) {
    const std::size_t keep = std::min(n, c.def.max_log - std::min(c.def.max_log, c.out.log.size()));
    c.out.log.append(p, keep);
    c.out.log_dropped += n - keep;
  });
  readAvailable(c.report_fd, [&](const char* p, std::size_t n) {
    c.received += n;
    if (c.received <= c.def.max_report + 5 * 1024) c.inbox.append(p, n);
  });
  while (c.inbox.size() >= 5) {
    std::uint32_t len = 0;
    std::memcpy(&len, c.inbox.data() + 1, 4);
    if (c.inbox.size() < 5 + std::size_t{len}) break;
    const char kind = c.inbox[0];
    std::string body = c.inbox.substr(5, len);
    c.inbox.erase(0, 5 + std::size_t{len});
    if (kind == kReport) {
      c.out.report = std::move(body);
      c.got_report = true;
    } else if (kind == kThrew || kind == kNoMemory) {
      c.out.end = kind == kThrew ? SandboxEnd::kError : SandboxEnd::kOutOfMemory;
      c.out.message = std::move(body);
    } else if (kind == kFrame) {
      c.out.frames.push_back(std::move(body));
    }
  }
  if (c.killed) return;
  const std::string status_file = "/proc/" + std::to_string(c.pid) + "/status";
  c.out.peak_memory = std::max(c.out.peak_memory, readVmPeak(status_file.c_str()));
  const double elapsed = std::chrono::duration<double>(Clock::now() - c.started).count();
  if (c.received > c.def.max_report) {
    c.killed_for = SandboxEnd::kReportTooLarge;
    c.killed = true;
  } else if (c.def.wall_limit > 0 && elapsed > c.def.wall_limit) {
    c.killed_for = SandboxEnd::kWallLimit;
    c.killed = true;
  }
  if (c.killed) kill(-c.pid, SIGKILL);
}

namespace {

// How a reaped child ended, from what it sent, its wait status and its memory peak.
void classify(const SandboxDef& def, int wstatus, double cpu_time, bool killed,
              SandboxEnd killed_for, bool got_report, SandboxOutcome& out) {
  const bool near_limit = def.memory_limit > 0 && out.peak_memory >= def.memory_limit / 10 * 9;
  if (killed) {
    out.end = killed_for;
  } else if (got_report) {
    out.end = SandboxEnd::kReported;
  } else if (out.end == SandboxEnd::kError || out.end == SandboxEnd::kOutOfMemory) {
    if (near_limit) out.end = SandboxEnd::kOutOfMemory;
  } else if (WIFSIGNALED(wstatus)) {
    out.status = WTERMSIG(wstatus);
    out.end = def.cpu_limit > 0 && (out.status == SIGXCPU || cpu_time >= def.cpu_limit)
                  ? SandboxEnd::kCpuLimit
              : near_limit ? SandboxEnd::kOutOfMemory
                           : SandboxEnd::kSignaled;
  } else {
    out.status = WEXITSTATUS(wstatus);
    out.end = near_limit ? SandboxEnd::kOutOfMemory : SandboxEnd::kExitedWithoutReport;
  }
}

}  // namespace

std::vector<std::pair<int, SandboxOutcome>> SandboxSet::wait(int timeout_ms) {
  std::vector<pollfd> fds;
  for (const auto& c : children_) {
    fds.push_back({c->report_fd, POLLIN, 0});
    fds.push_back({c->log_fd, POLLIN, 0});
  }
  if (poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) fail("poll() failed");
  if (const int sig = g_interrupt.exchange(0); sig != 0) {
    for (auto& c : children_) kill(-c->pid, SIGKILL);
    signal(sig, SIG_DFL);
    raise(sig);  // the destructors of the stack run no further: kill first
  }
  std::vector<std::pair<int, SandboxOutcome>> ended;
  for (std::size_t i = 0; i < children_.size();) {
    Child& c = *children_[i];
    service(c);
    int wstatus = 0;
    rusage usage{};
    if (wait4(c.pid, &wstatus, WNOHANG, &usage) != c.pid) {
      ++i;
      continue;
    }
    c.out.wall_time = std::chrono::duration<double>(Clock::now() - c.started).count();
    service(c);  // what was still in the pipes
    kill(-c.pid, SIGKILL);
    c.out.peak_memory = std::max<std::uint64_t>(c.out.peak_memory, c.peak->bytes);
    const double cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    classify(c.def, wstatus, cpu, c.killed, c.killed_for, c.got_report, c.out);
    ended.emplace_back(c.id, std::move(c.out));
    close(c.report_fd);
    close(c.log_fd);
    munmap(c.peak, sizeof(SharedPeak));
    children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  // Not at every wake-up: the sweep reads /proc. A stray escaped a sandbox that still runs or
  // just ended, and each one ends at its limits at the latest.
  if (!ended.empty()) sweepStrays();
  return ended;
}

// Orphans of a sandbox's descendants are re-parented to this subreaper; none of them is ours.
void SandboxSet::sweepStrays() {
  for (const pid_t pid : childProcesses()) {
    if (std::any_of(children_.begin(), children_.end(),
                    [&](const auto& c) { return c->pid == pid; }))
      continue;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}

SandboxOutcome runSandboxed(const SandboxDef& def, const SandboxBody& body) {
  SandboxSet set;
  set.start(def, body);
  for (;;) {
    auto ended = set.wait(100);
    if (!ended.empty()) return std::move(ended.front().second);
  }
}

std::string SandboxOutcome::describe(const SandboxDef& def, std::string_view who_view) const {
  const std::string who(who_view);
  switch (end) {
    case SandboxEnd::kReported:
      return who + " reported";
    case SandboxEnd::kError:
      return who + " failed: " + message;
    case SandboxEnd::kOutOfMemory:
      return who + " ran out of its memory limit of " + sizeText(def.memory_limit) + " (peak " +
             sizeText(peak_memory) + ")" + (message.empty() ? "" : ": " + message);
    case SandboxEnd::kSignaled:
      return who + " died of signal " + signalName(status) + " before reporting";
    case SandboxEnd::kExitedWithoutReport:
      return who + " exited with status " + std::to_string(status) + " before reporting";
    case SandboxEnd::kWallLimit:
      return who + " exceeded the wall-clock limit of " + secondsText(def.wall_limit);
    case SandboxEnd::kCpuLimit:
      return who + " exceeded the CPU-time limit of " + secondsText(def.cpu_limit);
    case SandboxEnd::kReportTooLarge:
      return who + " sent more than " + sizeText(def.max_report) + "; it was killed";
  }
  return "";
}

std::uint64_t defaultMemoryLimit(int jobs) {
#if defined(__SANITIZE_ADDRESS__)
  (void)jobs;
  return 0;  // ASan reserves terabytes of address space for its shadow memory
#else
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;
  const double total = static_cast<double>(pages) * static_cast<double>(page);
  const double share = 0.8 * total / std::max(1, jobs);
  return static_cast<std::uint64_t>(std::min(share, 16.0 * 1024 * 1024 * 1024));
#endif
}

std::uint64_t parseMemorySize(std::string_view text, std::string_view option) {
  if (text == "0" || text == "none") return 0;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  std::string_view suffix(end, static_cast<std::size_t>(text.data() + text.size() - end));
  double scale = 1.0;
  if (suffix == "K" || suffix == "k") scale = 1024.0;
  if (suffix == "M" || suffix == "m") scale = 1024.0 * 1024;
  if (suffix == "G" || suffix == "g") scale = 1024.0 * 1024 * 1024;
  const bool known = suffix.empty() || scale != 1.0;
  const double bytes = value * scale;
  if (ec != std::errc() || !known || !std::isfinite(bytes) || bytes < 1024.0 * 1024 || bytes > 1e15)
    throw Error(std::string(option) + " '" + std::string(text) +
                "': expected a size of at least 1M such as 512M, 8G or 2.5G, or 'none'");
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace mrpb
