// A progress bar on stderr for long runs: done/total, failures, ETA. On a terminal it redraws
// one line; otherwise (CI logs, pipes) it prints one line per finished item.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace mrpb {

class Progress {
 public:
  Progress(std::size_t total, bool enabled);
  // One item finished; `label` says which and how.
  void advance(bool failed, const std::string& label);
  // A line of its own above the bar (e.g. a plugin's warning), printed even when disabled.
  void note(const std::string& line);
  void finish();

 private:
  std::string bar() const;

  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  bool enabled_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mrpb
