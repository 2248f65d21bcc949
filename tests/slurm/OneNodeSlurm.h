#pragma once
// A real one-node Slurm for a test suite (Debian's slurm-wlm and munge), started as root from a
// temporary folder and stopped by PID whatever the outcome:
// - a generated slurm.conf: one node with this machine's CPUs, one partition; proctrack/linuxproc,
//   task/none and select/cons_tres, so nothing needs cgroups; every daemon bound to 127.0.0.1 on
//   ports free at start;
// - a fresh munge key and `munged --force` on a socket in the folder;
// - munged, slurmctld and slurmd in the foreground as children of the test process, each made to
//   die with it (PR_SET_PDEATHSIG) should the test itself be killed;
// - ready when `sinfo` shows the node idle.
// The constructor throws SlurmStartError, with the daemons' logs, when the cluster does not come
// up (no root, no slurm-wlm); the suite then fails, loudly. Clients (sbatch, srun, ...) find the
// cluster through SLURM_CONF, which command() sets.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/RunExecutable.h"

namespace fj::test_support {

struct SlurmStartError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A batch job's end as `scontrol show job` tells it.
struct SlurmJobEnd {
  std::string state;      // COMPLETED, FAILED, CANCELLED, ...; "" when the wait timed out
  std::string exit_code;  // "0:0": the script's exit status and the signal that ended it
};

class OneNodeSlurm {
 public:
  static constexpr const char* kCluster = "fjtest";
  static constexpr const char* kPartition = "fj";
  static constexpr const char* kNode = "fjnode";

  explicit OneNodeSlurm(std::filesystem::path dir);
  ~OneNodeSlurm();
  OneNodeSlurm(const OneNodeSlurm&) = delete;
  OneNodeSlurm& operator=(const OneNodeSlurm&) = delete;

  // `command` through the shell with this cluster's SLURM_CONF; stdout and stderr together.
  RunResult run(const std::string& command) const;
  // The prefix that gives a shell command this cluster: "env SLURM_CONF=... ".
  std::string env() const;

  // `sbatch --parsable <arguments>` run in `folder` (the job's working folder); the job id, or ""
  // (sbatch's error is then in `out`).
  std::string submit(const std::filesystem::path& folder, const std::string& sbatch_arguments,
                     std::string* out = nullptr) const;
  // Waits until the job has ended (polling scontrol; sbatch --wait polls every few seconds).
  SlurmJobEnd wait(const std::string& job_id, std::chrono::seconds timeout) const;

  // Cancels every job, waits for them to end, then stops slurmd, slurmctld and munged by PID
  // (SIGTERM, SIGKILL after a grace period) and reaps them. Idempotent; the destructor calls it.
  void stop();

  std::vector<pid_t> daemon_pids() const;
  std::vector<int> ports() const { return {ctld_port_, slurmd_port_}; }
  const std::filesystem::path& conf() const { return conf_; }
  // The last lines of every daemon's log, for a failure message.
  std::string logs() const;

 private:
  struct Daemon {
    std::string name;
    pid_t pid = -1;
    std::filesystem::path log;
    mutable bool reaped = false;
    bool running() const;  // reaps it if it has exited
  };

  void start();
  void spawn(const std::string& name, const std::vector<std::string>& argv,
             const std::filesystem::path& log);
  void require_alive() const;  // throws SlurmStartError naming a daemon that has exited
  void write_conf() const;

  std::filesystem::path dir_, conf_;
  int ctld_port_ = 0, slurmd_port_ = 0;
  std::vector<Daemon> daemons_;  // in start order
};

}  // namespace fj::test_support
