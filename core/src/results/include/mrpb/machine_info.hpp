// The machine a result was measured on, recorded with every result (as OMPL's benchmark does).
#pragma once

#include <string>

namespace mrpb {

struct MachineInfo {
  std::string hostname;
  std::string cpu_model;  // from /proc/cpuinfo, "unknown" elsewhere
  int cores = 0;          // hardware threads
  std::string os;         // uname sysname + release
};

MachineInfo currentMachine();

// Local time now as ISO 8601 with offset, e.g. 2026-12-13T16:05:00+0000.
std::string timestampNow();

}  // namespace mrpb
