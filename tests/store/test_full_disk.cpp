// A full disk (issue 12, point 4): an event-log append is all or nothing, an artifact write that
// runs out of space throws (no crash in HDF5's close) and leaves nothing behind, and
// `audit --repair` cuts a torn last line and records that it did.
//
// Without root a file size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes write() fail or come up
// short exactly as a full disk does; as root a tmpfs of a few pages is really full.

#include "common/Skip.h"
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>

#include "TestUtil.h"
#include "common/TinyDisk.h"
#include "store/Artifact.h"
#include "store/EventLog.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

// Runs `body` in a child process whose files may not grow past `limit` bytes; returns the
// child's exit code (-1 when it died of a signal, e.g. a segfault).
int with_file_size_limit(std::uint64_t limit, const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing the process
    const rlimit r{limit, limit};
    if (setrlimit(RLIMIT_FSIZE, &r) != 0) _exit(100);
    int code = 101;
    try {
      code = body();
    } catch (...) {
      code = 102;
    }
    _exit(code);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

Content big_content() {
  return test::state_content(20000, 1000, 7);  // about 1 MB
}

TEST(FullDisk, AShortAppendIsRolledBackAndTheLogStaysWhole) {
  TempDir root;
  const EventLog log(log_path(root.path()));
  for (int k = 0; k < 3; ++k) log.append({{"type", "rendered"}, {"k", k}});
  const std::string before = bytes_of(log.file());
  // Room for 10 more bytes: the next line is written in part, then cut back.
  const int code = with_file_size_limit(before.size() + 10, [&] {
    try {
      log.append({{"type", "rendered"}, {"k", 3}, {"padding", std::string(200, 'p')}});
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      const bool clear = what.find("short write") != std::string::npos &&
                         what.find("nothing was appended") != std::string::npos;
      return clear ? 0 : 3;
    }
    return 4;  // appended past the limit?
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(bytes_of(log.file()), before);  // no torn line
  // The log goes on as if nothing had happened.
  log.append({{"type", "rendered"}, {"k", 4}});
  bool torn = true;
  const auto lines = log.read(&torn);
  EXPECT_FALSE(torn);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_FALSE(check_chain(lines, torn));
}

TEST(FullDisk, AnAppendThatCannotWriteAtAllLeavesTheLogAsItWas) {
  TempDir root;
  const EventLog log(log_path(root.path()));
  log.append({{"type", "rendered"}, {"k", 0}});
  const std::string before = bytes_of(log.file());
  const int code = with_file_size_limit(before.size(), [&] {
    try {
      log.append({{"type", "rendered"}, {"k", 1}});
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      return what.find("File too large") != std::string::npos &&
                     what.find("nothing was appended") != std::string::npos
                 ? 0
                 : 3;
    }
    return 4;
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(bytes_of(log.file()), before);
}

TEST(FullDisk, AnArtifactWriteThatRunsOutOfSpaceThrowsAndLeavesNothing) {
  TempDir root;
  const fs::path file = artifact_path(root.path(), "generate", std::string(64, 'a'));
  fs::create_directories(file.parent_path());
  const int code = with_file_size_limit(200000, [&] {
    Provenance p;
    p.key = std::string(64, 'a');
    try {
      write_artifact(file, big_content(), p);
    } catch (const ArtifactError& e) {
      // The system error is named, not only HDF5's call.
      return std::string(e.what()).find("File too large") != std::string::npos ? 0 : 3;
    }
    return 4;
  });
  EXPECT_EQ(code, 0) << "-1: the writer crashed";
  EXPECT_TRUE(fs::is_empty(file.parent_path()));  // no final file, no temporary
}

TEST(FullDisk, OnARealFullDiskTheWriteAndTheAppendFailCleanly) {
  test_support::TinyDisk disk(256 * 1024);
  if (!disk.mounted()) FJ_SKIP_UNLESS_CI("needs root to mount a tmpfs");
  const fs::path root = disk.path() / "results";
  const EventLog log(log_path(root));
  log.append({{"type", "rendered"}, {"k", 0}});
  const fs::path file = artifact_path(root, "generate", std::string(64, 'b'));
  Provenance p;
  p.key = std::string(64, 'b');
  try {
    write_artifact(file, big_content(), p);
    ADD_FAILURE() << "wrote 1 MB onto a 256 kB disk";
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(file.parent_path()));
  // Fill the disk to the last byte, then append lines until one fails: the log keeps only whole
  // lines.
  disk.fill_leaving(0);
  bool failed = false;
  for (int k = 1; k < 200 && !failed; ++k) {
    try {
      log.append({{"type", "rendered"}, {"k", k}, {"padding", std::string(300, 'p')}});
    } catch (const std::runtime_error& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(failed);
  bool torn = true;
  const auto lines = log.read(&torn);
  EXPECT_FALSE(torn);
  EXPECT_FALSE(check_chain(lines, torn));
}

TEST(FullDisk, AuditRepairCutsATornLastLineAndRecordsIt) {
  TempDir root;
  const std::string key = test::make_artifact(root.path(), "generate", "{seed: 1}");
  const fs::path log = log_path(root.path());
  const std::string whole = bytes_of(log);
  const std::string torn_text = R"({"key":")" + key + R"(","run":"x","seq":3,"sta)";
  {
    std::ofstream out(log, std::ios::binary | std::ios::app);
    out << torn_text;  // what a crash in the middle of an append leaves
  }
  // Appends refuse, and say what to do.
  try {
    EventLog(log).append({{"type", "rendered"}});
    ADD_FAILURE() << "appended after a torn line";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("audit --repair"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::audit(root.path(), "--all").rc, 1);

  const auto r = test::audit(root.path(), "--repair");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("cut a torn last line of " + std::to_string(torn_text.size()) + " bytes"),
            std::string::npos)
      << r.out;
  bool torn = true;
  const auto lines = EventLog(log).read(&torn);
  EXPECT_FALSE(torn);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(bytes_of(log).substr(0, whole.size()), whole);  // the whole lines are untouched
  const auto& e = *lines[2].event;
  EXPECT_EQ(e["type"], "repaired");
  EXPECT_EQ(e["removed_text"], torn_text);
  EXPECT_EQ(e["removed_bytes"], torn_text.size());
  EXPECT_EQ(e["removed_sha256"], Sha256::of(torn_text));
  EXPECT_EQ(e["truncated_at"], whole.size());
  // The audit passes and shows the repair; appends work again; a second repair does nothing.
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 0) << report.dump(2);
  EXPECT_EQ(test::findings(report, "log_repaired").size(), 1u) << report.dump(2);
  test::make_artifact(root.path(), "generate", "{seed: 2}");
  const auto again = test::audit(root.path(), "--repair");
  EXPECT_EQ(again.rc, 0);
  EXPECT_NE(again.out.find("nothing to repair"), std::string::npos) << again.out;
  EXPECT_EQ(EventLog(log).read().size(), 5u);
}

}  // namespace
}  // namespace fj::store
