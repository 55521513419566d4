// The children of this process, as the kernel lists them; for sweeping strays a sandbox's
// descendants leave behind.
#pragma once

#include <sys/types.h>

#include <optional>
#include <vector>

namespace mrpb {

// From each thread's /proc children list: one read per thread. Nullopt where the kernel keeps no
// such lists (built without CONFIG_PROC_CHILDREN). A child forked or reaped meanwhile may be
// missed or still listed.
std::optional<std::vector<pid_t>> childProcessesFromTaskLists();

// From every process's /proc stat file (its parent's pid): one read per process on the machine.
std::vector<pid_t> childProcessesFromStatFiles();

// The first where the kernel has it, else the second.
std::vector<pid_t> childProcesses();

}  // namespace mrpb
