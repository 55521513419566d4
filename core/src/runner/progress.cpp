#include "mrpb/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace mrpb {

namespace {

std::string clockText(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::size_t total, bool enabled)
    : total_(total),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

std::string Progress::bar() const {
  constexpr int kWidth = 30;
  const double frac = total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const int filled = static_cast<int>(frac * kWidth);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta =
      done_ == 0 ? 0.0 : elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  char buf[160];
  std::snprintf(buf, sizeof(buf), "[%s%s] %zu/%zu done, %zu failed, elapsed %s, ETA %s",
                std::string(static_cast<std::size_t>(filled), '#').c_str(),
                std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), done_, total_,
                failed_, clockText(elapsed).c_str(), done_ == 0 ? "?" : clockText(eta).c_str());
  return buf;
}

void Progress::advance(bool failed, const std::string& label) {
  ++done_;
  if (failed) ++failed_;
  if (!enabled_) return;
  if (tty_)
    std::fprintf(stderr, "\r\033[K%s  %s", bar().c_str(), label.c_str());
  else
    std::fprintf(stderr, "%s  %s\n", bar().c_str(), label.c_str());
  std::fflush(stderr);
}

void Progress::note(const std::string& line) {
  if (enabled_ && tty_)
    std::fprintf(stderr, "\r\033[K%s\n%s", line.c_str(), bar().c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && tty_ && done_ > 0) std::fprintf(stderr, "\n");
}

}  // namespace mrpb
