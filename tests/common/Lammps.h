#pragma once
// Running Debian's LAMMPS from a test: finding the executable (the tests that need it skip
// without it, naming the package) and running one input script in a folder.

#include "common/Skip.h"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "common/RunExecutable.h"
#include "common/TempDir.h"

namespace fj::test_support {

// The LAMMPS executable on the PATH, under the names Debian and source builds give it.
inline std::optional<std::string> lammps_executable() {
  for (const char* name : {"lmp", "lmp_serial", "lmp_stable"}) {
    const RunResult r = run_shell(std::string("command -v ") + name + " 2>/dev/null");
    if (r.rc == 0 && !r.out.empty()) return r.out.substr(0, r.out.find('\n'));
  }
  return std::nullopt;
}

// Declares `lmp`, the executable, or skips the test with the reason.
#define FJ_REQUIRE_LAMMPS(lmp)                                                                 \
  const std::optional<std::string> lmp = ::fj::test_support::lammps_executable();              \
  if (!lmp)                                                                                    \
    FJ_SKIP_UNLESS_CI("no LAMMPS executable (lmp, lmp_serial, lmp_stable) on the PATH: "       \
                      "install Debian's lammps (scripts/setup-debian.sh, `make setup`, does) to " \
                      "test the interchange against it")

// Runs LAMMPS on `script` in `dir`; the text of its log. A failed run fails the test, with the
// log.
inline std::string run_lammps(const std::string& lmp, const std::filesystem::path& dir,
                              const std::string& script) {
  std::ofstream(dir / "in.lmp") << script;
  const std::string cmd = "cd " + quote(dir.string()) + " && " + quote(lmp) +
                          " -in in.lmp -log log.lammps -screen none -nocite 2>&1";
  const RunResult r = run_shell(cmd);
  std::ifstream f(dir / "log.lammps");
  std::stringstream log;
  log << f.rdbuf();
  EXPECT_EQ(r.rc, 0) << r.out << log.str();
  return log.str();
}

}  // namespace fj::test_support
