// Test 6: a writer killed with SIGKILL in the middle of a large write leaves no file under the
// final name; the next run writes it cleanly (and removes the dead writer's temporary file).

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "TestUtil.h"
#include "store/Artifact.h"
#include "store/CanonicalParams.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

// Starts the helper writer with stdout on a pipe; returns its pid and the read end.
pid_t spawn_writer(const std::vector<std::string>& args, int* out_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    std::string exe = FJ_WRITER_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  *out_fd = fds[0];
  return pid;
}

std::string read_line(int fd) {
  std::string line;
  char c;
  while (read(fd, &c, 1) == 1 && c != '\n') line += c;
  return line;
}

TEST(Crash, SigkillMidWriteLeavesNoFinalFileAndTheNextRunWritesCleanly) {
  test::TempDir root;
  const std::size_t n = 200000;  // about 10 MB of datasets
  YAML::Node params;
  params["n"] = n;
  const std::string key = compute_key("crash", 1, params, {});
  const fs::path final_path = artifact_path(root.path(), "crash", key);

  int fd = -1;
  const pid_t pid =
      spawn_writer({"write", root.path().string(), std::to_string(n), "particles/all/mass"}, &fd);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(read_line(fd), "paused");  // diameter, inertia, mass written; more to come
  std::vector<fs::path> temporaries;
  for (const auto& e : fs::directory_iterator(final_path.parent_path()))
    if (is_temporary_name(e.path())) temporaries.push_back(e.path());
  ASSERT_EQ(temporaries.size(), 1u);
  EXPECT_GT(fs::file_size(temporaries[0]), 1000000u);  // really in the middle of a large write
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  close(fd);
  ASSERT_TRUE(WIFSIGNALED(status));

  EXPECT_FALSE(fs::exists(final_path));
  EXPECT_TRUE(fs::exists(temporaries[0]));
  // The audit sees the interrupted run and the leftover, and nothing under the final name.
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(test::findings(report, "interrupted_run").size(), 1u) << report.dump(2);
  EXPECT_EQ(test::findings(report, "temporary_file").size(), 1u) << report.dump(2);
  EXPECT_EQ(report["artifacts_checked"], 0);

  const auto again = test::run(std::string(FJ_WRITER_EXE) + " write " +
                               test::quote(root.path().string()) + " " + std::to_string(n));
  ASSERT_EQ(again.rc, 0) << again.out;
  EXPECT_NE(again.out.find("key " + key), std::string::npos);
  const Artifact art = read_artifact(final_path);
  EXPECT_EQ(art.content.at("particles/all/position").shape, (std::vector<std::uint64_t>{n, 2}));
  EXPECT_FALSE(fs::exists(temporaries[0]));  // the dead writer's file was removed
  // Only the first, killed run is still reported, as history (a warning): the later run of the
  // same key completed it. The store itself is clean.
  const auto after = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 0) << after.dump(2);
  EXPECT_EQ(test::findings(after, "interrupted_run").size(), 0u);
  EXPECT_EQ(test::findings(after, "interrupted_then_completed").size(), 1u) << after.dump(2);
  EXPECT_EQ(test::findings(after, "temporary_file").size(), 0u);
  EXPECT_EQ(test::findings(after, "artifact_unlogged").size(), 0u);
  EXPECT_EQ(test::findings(after, "artifact_modified").size(), 0u);
}

}  // namespace
}  // namespace fj::store
