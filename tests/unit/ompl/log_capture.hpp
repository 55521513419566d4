// A host that keeps every message the planner code logs, for tests of what OMPL reports.
#pragma once

#include <string>
#include <vector>

#include "mrpb/planner.hpp"

namespace mrpb::ompl_test {

class LogCapture {
 public:
  Host host() const { return Host(&host_); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  static void keep(void* context, mrpb_log_level, const char* message) {
    static_cast<LogCapture*>(context)->messages_.emplace_back(message);
  }
  std::vector<std::string> messages_;
  mrpb_host host_{sizeof(mrpb_host), this, &LogCapture::keep};
};

}  // namespace mrpb::ompl_test
