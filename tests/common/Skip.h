#pragma once
// A test that cannot run here (no LAMMPS, no hdf5-tools, not root) says why on stderr, where a
// reader of the log sees it, and is skipped. In CI (environment CI=true) it fails instead: CI
// installs every dependency and runs as root (.ci/run), so a skip there means a test that
// silently stopped testing.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fj::test_support {
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}
}  // namespace fj::test_support

#define FJ_SKIP_UNLESS_CI(reason)                                                              \
  do {                                                                                         \
    const std::string fj_skip_reason = (reason);                                               \
    if (::fj::test_support::in_ci()) FAIL() << "cannot run, and CI=true: " << fj_skip_reason;  \
    std::fprintf(stderr, "\n*** SKIPPED %s.%s: %s\n",                                          \
                 ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name(),   \
                 ::testing::UnitTest::GetInstance()->current_test_info()->name(),              \
                 fj_skip_reason.c_str());                                                      \
    GTEST_SKIP() << fj_skip_reason;                                                            \
  } while (0)
