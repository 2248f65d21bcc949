#pragma once
// Shared helpers of the stage tests: a temporary results folder, running a stage executable
// (found through the build paths the test target defines), reading the event log.

#include "common/Files.h"
#include "common/RunExecutable.h"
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

using fj::test_support::run;
using fj::test_support::RunResult;

// A stage run with the smoke params, one thread, under `root`.
inline RunResult stage(const std::string& exe, const fs::path& root,
                       std::vector<std::string> args) {
  args.insert(args.begin(),
              {"--params", FJ_SMOKE_PARAMS, "--root", root.string(), "--threads", "1"});
  return run(exe, args, root.parent_path());
}

using fj::test_support::read_lines;

}  // namespace fj::stages::test
