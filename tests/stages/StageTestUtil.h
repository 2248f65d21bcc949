#pragma once
// Shared helpers of the stage tests: a temporary results folder, running a stage executable
// (found through the build paths the test target defines), reading the event log.

#include "common/TempDir.h"
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fj::stages::test {

namespace fs = std::filesystem;

using fj::test_support::quote;
using fj::test_support::TempDir;

struct RunResult {
  int rc = -1;
  std::string out;  // stdout: the artifact path
  std::string err;  // stderr
  std::string path() const { return out.substr(0, out.find('\n')); }
};

// Runs `exe args...` through the shell, stdout and stderr captured separately.
inline RunResult run(const std::string& exe, const std::vector<std::string>& args,
                     const fs::path& scratch) {
  const fs::path err_file = scratch / "stderr.txt";
  std::string cmd = quote(exe);
  for (const auto& a : args) {
    cmd += ' ';  // appended piecewise: "x" + string trips GCC 12's -Wrestrict false positive
    cmd += quote(a);
  }
  cmd += " 2>";
  cmd += quote(err_file.string());
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  r.err.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

// A stage run with the smoke params, one thread, under `root`.
inline RunResult stage(const std::string& exe, const fs::path& root,
                       std::vector<std::string> args) {
  args.insert(args.begin(),
              {"--params", FJ_SMOKE_PARAMS, "--root", root.string(), "--threads", "1"});
  return run(exe, args, root.parent_path());
}

inline std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace fj::stages::test
