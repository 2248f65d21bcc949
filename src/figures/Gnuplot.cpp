#include "figures/Gnuplot.h"

#include "pipeline/paths/PlainPath.h"

#include <cerrno>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fj::figures {

namespace {

std::string plain(const std::filesystem::path& p, const char* what) {
  const std::string s = p.string();
  if (!pipeline::is_plain_path(s))
    throw std::invalid_argument(std::string(what) + " '" + s +
                                "' is not a plain path [A-Za-z0-9_./-]");
  return s;
}

}  // namespace

std::string run_gnuplot(const GnuplotJob& job) {
  const std::string script = plain(job.script, "gnuplot script");
  const std::string scriptdir = plain(job.script.parent_path().empty() ? "." : job.script.parent_path(),
                                      "script folder");
  const std::string datadir = plain(job.datadir, "data folder");
  const std::string outfile = plain(job.outfile, "output file");
  if (job.terminal != "pdf" && job.terminal != "png")
    throw std::invalid_argument("terminal '" + job.terminal + "' is neither pdf nor png");
  const std::string vars = "scriptdir='" + scriptdir + "'; datadir='" + datadir + "'; outfile='" +
                           outfile + "'; terminal='" + job.terminal + "'";

  int err_pipe[2];
  if (pipe2(err_pipe, O_CLOEXEC) != 0)
    throw GnuplotError(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // stdin and stdout from/to /dev/null (gnuplot writes its figure to outfile); stderr to us.
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);

  std::vector<std::string> args = {"gnuplot", "-e", vars, script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(err_pipe[1]);
  if (rc != 0) {
    close(err_pipe[0]);
    throw GnuplotError(std::string("cannot run gnuplot (is it on PATH?): ") + std::strerror(rc));
  }
  std::string err;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(err_pipe[0], buf, sizeof buf);
    if (n > 0) {
      err.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(err_pipe[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw GnuplotError(std::string("waitpid: ") + std::strerror(errno));
  }
  if (WIFSIGNALED(status))
    throw GnuplotError("gnuplot " + script + " was killed by signal " +
                       std::to_string(WTERMSIG(status)) + (err.empty() ? "" : ":\n" + err));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw GnuplotError("gnuplot " + script + " failed (exit " +
                       std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" +
                       (err.empty() ? "" : ":\n" + err));
  return err;
}

}  // namespace fj::figures
