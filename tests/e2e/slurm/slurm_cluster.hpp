// A single-node Slurm cluster on localhost for one test: munged, slurmctld and slurmd started
// in the foreground as this process's children, with a munge key, slurm.conf, state, spool, pid
// and log files in a temp folder, and stopped when the object goes (the daemons also get
// SIGTERM if this process dies first). Clients find it through SLURM_CONF, set here.
#pragma once

#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "process.hpp"

namespace mrpb::testing {

class SlurmCluster {
 public:
  // Empty when every program is installed; else which one is not.
  static std::string missingProgram() {
    for (const char* p :
         {"/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/bin/sbatch",
          "/usr/bin/squeue", "/usr/bin/scontrol", "/usr/bin/scancel", "/usr/bin/flock"})
      if (!std::filesystem::exists(p)) return p;
    return {};
  }

  explicit SlurmCluster(const std::filesystem::path& dir) : dir_(dir) {
    for (const char* sub : {"state", "spool", "log"})
      std::filesystem::create_directories(dir / sub);
    // munged checks that its socket's folder is reachable by every user.
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all |
                                          std::filesystem::perms::group_exec |
                                          std::filesystem::perms::others_exec);
    writeMungeKey();
    writeSlurmConf();
    setenv("SLURM_CONF", conf().c_str(), 1);
  }

  ~SlurmCluster() {
    if (!pids_.empty()) {
      run({"/usr/bin/scancel", "--full", "--user=" + user()});
      waitFor([this] { return queue().empty(); }, std::chrono::seconds(20));
    }
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) stop(*it);
  }

  // Starts the daemons and waits for the node to be idle; the error, with the logs, or "".
  std::string start() {
    pids_.push_back(spawn({"/usr/sbin/munged", "-F", "--force", "--socket=" + socket(),
                           "--key-file=" + (dir_ / "munge.key").string(),
                           "--pid-file=" + (dir_ / "munged.pid").string(),
                           "--seed-file=" + (dir_ / "munged.seed").string(),
                           "--log-file=" + log("munged.log").string()},
                          log("munged.out")));
    if (!waitFor([this] { return std::filesystem::exists(socket()); }, std::chrono::seconds(10)))
      return "munged did not start: " + readWholeFile(log("munged.out"));
    pids_.push_back(spawn({"/usr/sbin/slurmctld", "-D", "-i", "-f", conf()}, log("slurmctld.out")));
    pids_.push_back(spawn({"/usr/sbin/slurmd", "-D", "-f", conf()}, log("slurmd.out")));
    if (!waitFor(
            [this] {
              return run({"/usr/bin/sinfo", "-h", "-o", "%T"}).out == "idle\n";
            },
            std::chrono::seconds(30)))
      return "the node did not become idle:\n" + readWholeFile(log("slurmctld.out")) +
             readWholeFile(log("slurmd.out"));
    return {};
  }

  // A client command of this cluster.
  ProcessResult run(const std::vector<std::string>& argv) const { return runProcess(argv, dir_); }

  // `squeue` lines "JOBID STATE" of every job, array tasks as ARRAYID_TASK.
  std::string queue() const { return run({"/usr/bin/squeue", "-h", "-o", "%i %T"}).out; }

  template <class Pred>
  static bool waitFor(Pred done, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (!done()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return true;
  }

  std::filesystem::path log(const std::string& name) const { return dir_ / "log" / name; }

 private:
  std::string conf() const { return (dir_ / "slurm.conf").string(); }
  std::string socket() const { return (dir_ / "munge.socket").string(); }

  static std::string user() { return getpwuid(getuid())->pw_name; }

  static std::string hostname() {
    char name[256] = {};
    gethostname(name, sizeof name - 1);
    const std::string full = name;
    return full.substr(0, full.find('.'));
  }

  // A TCP port nobody listens on now (the kernel's pick for port 0).
  static int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    close(fd);
    return ntohs(a.sin_port);
  }

  void writeMungeKey() const {
    const auto key = dir_ / "munge.key";
    std::ifstream random("/dev/urandom", std::ios::binary);
    std::string bytes(1024, '\0');
    random.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(key, std::ios::binary) << bytes;
    std::filesystem::permissions(key, std::filesystem::perms::owner_read);
  }

  // No cgroups, accounting or systemd: process tracking by parentage, one node of 2 CPUs.
  void writeSlurmConf() const {
    const std::string host = hostname(), d = dir_.string();
    std::ofstream f(conf());
    f << "ClusterName=mrpbtest\nSlurmctldHost=" << host << "(127.0.0.1)\n"
      << "SlurmctldPort=" << freePort() << "\nSlurmdPort=" << freePort() << "\n"
      << "SlurmUser=" << user() << "\nSlurmdUser=" << user() << "\n"
      << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket() << "\n"
      << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
      << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nMpiDefault=none\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\n"
      << "JobCompType=jobcomp/none\nJobAcctGatherType=jobacct_gather/none\n"
      << "AccountingStorageType=accounting_storage/none\n"
      << "ReturnToService=2\nSlurmdParameters=config_overrides\n"
      << "NodeName=" << host << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
      << "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
  }

  static pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& out) {
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // the test died: so do its daemons
      if (!freopen(out.c_str(), "w", stdout) || !freopen(out.c_str(), "a", stderr)) _exit(126);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    return pid;
  }

  static void stop(pid_t pid) {
    kill(pid, SIGTERM);
    const bool ended =
        waitFor([pid] { return waitpid(pid, nullptr, WNOHANG) == pid; }, std::chrono::seconds(10));
    if (!ended) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }

  std::filesystem::path dir_;
  std::vector<pid_t> pids_;
};

}  // namespace mrpb::testing
