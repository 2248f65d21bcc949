#pragma once
// Running an executable from a test: through the shell, stdout and stderr captured separately.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/TempDir.h"

namespace fj::test_support {

struct RunResult {
  int rc = -1;
  std::string out;  // stdout: the artifact path
  std::string err;  // stderr
  std::string path() const { return out.substr(0, out.find('\n')); }
};

// Runs a command line through the shell: its stdout and exit code (-1 if it did not exit).
inline RunResult run_shell(const std::string& command) {
  RunResult r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `exe args...` through the shell, stdout and stderr captured separately.
inline RunResult run(const std::string& exe, const std::vector<std::string>& args,
                     const std::filesystem::path& scratch) {
  const std::filesystem::path err_file = scratch / "stderr.txt";
  std::string cmd = quote(exe);
  for (const auto& a : args) {
    cmd += ' ';  // appended piecewise: "x" + string trips GCC 12's -Wrestrict false positive
    cmd += quote(a);
  }
  cmd += " 2>";
  cmd += quote(err_file.string());
  RunResult r = run_shell(cmd);
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

}  // namespace fj::test_support
