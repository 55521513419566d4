// A host that keeps every message the planner code logs, for tests of what OMPL reports.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "mrpb/planner.hpp"

namespace mrpb::ompl_test {

class LogCapture {
 public:
  Host host() const { return Host(&host_); }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  static void keep(const mrpb_host* host, mrpb_log_level, const char* message) {
    static_cast<LogCapture*>(host->host_data)->messages_.emplace_back(message);
  }
  static const void* extension(const mrpb_host*, const char* id) {
    static const mrpb_host_log log{sizeof(mrpb_host_log), &LogCapture::keep};
    return std::strcmp(id, MRPB_HOST_EXT_LOG) == 0 ? &log : nullptr;
  }
  std::vector<std::string> messages_;
  mrpb_host host_{sizeof(mrpb_host), this, &LogCapture::extension};
};

}  // namespace mrpb::ompl_test
