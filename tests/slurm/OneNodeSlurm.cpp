#include "slurm/OneNodeSlurm.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "common/TempDir.h"

namespace fj::test_support {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// Ports on 127.0.0.1 that nothing listens on now: each bound to port 0 and read back, all held
// until every one is chosen so that they differ.
std::vector<int> free_loopback_ports(std::size_t n) {
  std::vector<int> fds, ports;
  for (std::size_t k = 0; k < n; ++k) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      throw SlurmStartError(std::string("no free port on 127.0.0.1: ") + std::strerror(errno));
    fds.push_back(fd);
    ports.push_back(ntohs(a.sin_port));
  }
  for (int fd : fds) close(fd);
  return ports;
}

// The program's path from PATH, or from the sbin folders a non-login root shell may lack.
fs::path find_program(const std::string& name) {
  std::string dirs = std::getenv("PATH") ? std::getenv("PATH") : "";
  dirs += ":/usr/sbin:/sbin:/usr/local/sbin";
  std::istringstream in(dirs);
  std::string dir;
  while (std::getline(in, dir, ':'))
    if (!dir.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0)
      return fs::path(dir) / name;
  throw SlurmStartError(name + " is not installed: `make setup` installs slurm-wlm and munge");
}

std::string tail(const fs::path& file, std::size_t lines) {
  std::ifstream in(file);
  if (!in) return "    (no " + file.string() + ")\n";
  std::deque<std::string> last;
  std::string line;
  while (std::getline(in, line)) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += "    " + l + "\n";
  return out;
}

// SIGTERM, then SIGKILL after `grace`; reaps the child either way. Only a child not yet reaped
// is signalled: its pid cannot have been given to another process.
void stop_child(pid_t pid, std::chrono::milliseconds grace) {
  kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (std::chrono::steady_clock::now() < deadline) {
    const pid_t r = waitpid(pid, nullptr, WNOHANG);
    if (r == pid || (r < 0 && errno == ECHILD)) return;
    std::this_thread::sleep_for(20ms);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

std::size_t memory_mb() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  while (in >> key >> kb)
    if (key == "MemTotal:") return kb / 1024;
  return 2048;
}

}  // namespace

OneNodeSlurm::OneNodeSlurm(fs::path dir) : dir_(std::move(dir)), conf_(dir_ / "slurm.conf") {
  try {
    start();
  } catch (...) {
    stop();
    throw;
  }
}

OneNodeSlurm::~OneNodeSlurm() {
  stop();
}

void OneNodeSlurm::start() {
  for (const char* sub : {"state", "spool"}) fs::create_directories(dir_ / sub);
  const auto ports = free_loopback_ports(2);
  ctld_port_ = ports[0];
  slurmd_port_ = ports[1];

  {  // munge: a fresh key readable by root alone, as munged demands
    std::random_device rd;
    std::string key(1024, '\0');
    for (char& c : key) c = static_cast<char>(rd() & 0xff);
    const fs::path file = dir_ / "munge.key";
    std::ofstream(file, std::ios::binary) << key;
    fs::permissions(file, fs::perms::owner_read);
  }
  // --force: the key's folder is under /tmp, which others may write to.
  spawn("munged",
        {find_program("munged"), "--foreground", "--force",
         "--socket=" + (dir_ / "munge.socket").string(),
         "--key-file=" + (dir_ / "munge.key").string(),
         "--pid-file=" + (dir_ / "munged.pid").string(),
         "--log-file=" + (dir_ / "munged.log").string(),
         "--seed-file=" + (dir_ / "munged.seed").string()},
        dir_ / "munged.out");
  for (auto until = std::chrono::steady_clock::now() + 15s; !fs::exists(dir_ / "munge.socket");) {
    require_alive();
    if (std::chrono::steady_clock::now() > until)
      throw SlurmStartError("munged did not create its socket within 15 s");
    std::this_thread::sleep_for(20ms);
  }

  write_conf();
  spawn("slurmctld", {find_program("slurmctld"), "-D", "-f", conf_.string()},
        dir_ / "slurmctld.out");
  spawn("slurmd", {find_program("slurmd"), "-D", "-f", conf_.string(), "-N", kNode},
        dir_ / "slurmd.out");
  std::string state;
  for (auto until = std::chrono::steady_clock::now() + 60s;;) {
    require_alive();
    state = run(std::string("sinfo --noheader --nodes=") + kNode + " --format=%T").out;
    if (state.rfind("idle", 0) == 0) break;
    if (std::chrono::steady_clock::now() > until)
      throw SlurmStartError("the node is not idle after 60 s; sinfo says: " + state);
    std::this_thread::sleep_for(100ms);
  }
}

void OneNodeSlurm::write_conf() const {
  const auto cpus = sysconf(_SC_NPROCESSORS_ONLN);
  std::ofstream c(conf_);
  c << "# A one-node cluster for one test suite (tests/slurm/OneNodeSlurm.cpp); everything in\n"
    << "# " << dir_.string() << ", every daemon on 127.0.0.1.\n"
    << "ClusterName=" << kCluster << "\n"
    << "SlurmctldHost=localhost(127.0.0.1)\n"
    << "SlurmctldPort=" << ctld_port_ << "\n"
    << "SlurmdPort=" << slurmd_port_ << "\n"
    << "CommunicationParameters=NoInAddrAny,NoCtldInAddrAny\n"
    << "SlurmUser=root\nSlurmdUser=root\n"
    << "AuthType=auth/munge\nCredType=cred/munge\n"
    << "AuthInfo=socket=" << (dir_ / "munge.socket").string() << "\n"
    << "StateSaveLocation=" << (dir_ / "state").string() << "\n"
    << "SlurmdSpoolDir=" << (dir_ / "spool").string() << "\n"
    << "SlurmctldPidFile=" << (dir_ / "slurmctld.pid").string() << "\n"
    << "SlurmdPidFile=" << (dir_ / "slurmd.pid").string() << "\n"
    << "SlurmctldLogFile=" << (dir_ / "slurmctld.log").string() << "\n"
    << "SlurmdLogFile=" << (dir_ / "slurmd.log").string() << "\n"
    << "# No cgroups: processes tracked through their parents, tasks not bound to CPUs.\n"
    << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
    << "# Cores and memory are consumed, as on most clusters: a step takes its CPUs and memory.\n"
    << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core_Memory\nDefMemPerCPU=256\n"
    << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
    << "JobCompType=jobcomp/none\nMpiDefault=none\nSwitchType=switch/none\n"
    << "ReturnToService=2\nKillWait=2\n"
    << "NodeName=" << kNode << " NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=" << cpus
    << " RealMemory=" << memory_mb() / 2 << " State=UNKNOWN\n"
    << "PartitionName=" << kPartition << " Nodes=" << kNode
    << " Default=YES MaxTime=INFINITE State=UP\n";
}

void OneNodeSlurm::spawn(const std::string& name, const std::vector<std::string>& argv,
                         const fs::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw SlurmStartError("fork: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // Dies with the test process, even if that is killed before it can stop us.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int in = open("/dev/null", O_RDONLY);
    if (out >= 0) {
      dup2(out, 1);
      dup2(out, 2);
    }
    if (in >= 0) dup2(in, 0);
    execv(args[0], args.data());
    _exit(127);
  }
  daemons_.push_back({name, pid, log});
}

void OneNodeSlurm::require_alive() const {
  for (const auto& d : daemons_)
    if (!d.running()) throw SlurmStartError(d.name + " (pid " + std::to_string(d.pid) + ") exited");
}

void OneNodeSlurm::stop() {
  if (daemons_.empty()) return;
  bool ctld = false;
  for (const auto& d : daemons_) ctld = ctld || (d.name == "slurmctld" && d.running());
  if (ctld) {  // no step may outlive the cluster
    run(std::string("scancel --partition=") + kPartition);
    for (auto until = std::chrono::steady_clock::now() + 20s;
         std::chrono::steady_clock::now() < until;) {
      const RunResult q = run("squeue --noheader --format=%i");
      if (q.rc != 0 || q.out.find_first_not_of(" \n") == std::string::npos) break;
      std::this_thread::sleep_for(100ms);
    }
  }
  for (auto d = daemons_.rbegin(); d != daemons_.rend(); ++d)
    if (d->running()) stop_child(d->pid, 10s);
  daemons_.clear();
}

bool OneNodeSlurm::Daemon::running() const {
  if (!reaped && waitpid(pid, nullptr, WNOHANG) != 0) reaped = true;  // exited (or not ours)
  return !reaped;
}

std::vector<pid_t> OneNodeSlurm::daemon_pids() const {
  std::vector<pid_t> out;
  for (const auto& d : daemons_) out.push_back(d.pid);
  return out;
}

std::string OneNodeSlurm::env() const {
  return "env SLURM_CONF=" + quote(conf_.string()) + " ";
}

RunResult OneNodeSlurm::run(const std::string& command) const {
  return run_shell("export SLURM_CONF=" + quote(conf_.string()) + "; (" + command + ") 2>&1");
}

std::string OneNodeSlurm::submit(const fs::path& folder, const std::string& sbatch_arguments,
                                 std::string* out) const {
  const RunResult r =
      run("cd " + quote(folder.string()) + " && sbatch --parsable " + sbatch_arguments);
  if (out != nullptr) *out = r.out;
  static const std::regex id("^([0-9]+)(;[^\\s]*)?\\s*$");
  std::smatch m;
  return r.rc == 0 && std::regex_search(r.out, m, id) ? m[1].str() : "";
}

SlurmJobEnd OneNodeSlurm::wait(const std::string& job_id, std::chrono::seconds timeout) const {
  static const std::set<std::string> kNotOver = {"PENDING",    "CONFIGURING", "RUNNING",
                                                 "COMPLETING", "SUSPENDED",   "REQUEUED",
                                                 "RESIZING",   "SIGNALING",   "STAGE_OUT"};
  static const std::regex state("JobState=(\\S+)"), exit_code("ExitCode=(\\S+)");
  for (auto until = std::chrono::steady_clock::now() + timeout;
       std::chrono::steady_clock::now() < until;) {
    const std::string text = run("scontrol --oneliner show job " + job_id).out;
    std::smatch s, e;
    if (std::regex_search(text, s, state) && !kNotOver.count(s[1].str())) {
      std::regex_search(text, e, exit_code);
      return {s[1].str(), e.size() > 1 ? e[1].str() : ""};
    }
    std::this_thread::sleep_for(100ms);
  }
  return {};
}

std::string OneNodeSlurm::logs() const {
  std::string out;
  for (const char* f :
       {"munged.out", "munged.log", "slurmctld.out", "slurmctld.log", "slurmd.out", "slurmd.log"})
    out += "  " + std::string(f) + ":\n" + tail(dir_ / f, 15);
  return out;
}

}  // namespace fj::test_support
