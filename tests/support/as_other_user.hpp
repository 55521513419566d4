// File permissions mean nothing to root, which is who runs CI: tests of read-only files run
// their check in a child process that first drops to the unprivileged user `nobody`.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <functional>

namespace mrpb::testing {

// Exit status of the child: 0 when check() returned true, 1 when false, 77 when it could not
// become an unprivileged user (the caller skips).
inline int runUnprivileged(const std::function<bool()>& check) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(77);
    _exit(check() ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace mrpb::testing
