// The event log: the chain itself; test 4 (an edited, deleted or swapped line: the audit
// reports the first broken link), and test 5 (4 processes appending 500 events each at once).

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <regex>
#include <thread>

#include "TestUtil.h"
#include "store/EventLog.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

// A log of `n` lines from finished stage runs (valid against the store as well).
void make_log(const fs::path& root, int runs) {
  for (int k = 0; k < runs; ++k)
    test::make_artifact(root, "generate", "{seed: " + std::to_string(k) + "}", {},
                        static_cast<unsigned>(k));
}

TEST(EventLog, LinesAreChainedFromGenesis) {
  TempDir root;
  const EventLog log(log_path(root.path()));
  for (int k = 0; k < 5; ++k) log.append({{"type", "rendered"}, {"k", k}});
  bool torn = true;
  const auto lines = log.read(&torn);
  EXPECT_FALSE(torn);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ((*lines[0].event)["prev"], kGenesis);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    EXPECT_EQ((*lines[k].event)["seq"], k + 1);
    EXPECT_EQ((*lines[k].event)["k"], k);
    if (k > 0) {
      EXPECT_EQ((*lines[k].event)["prev"], Sha256::of(lines[k - 1].text));
    }
  }
  EXPECT_FALSE(check_chain(lines, torn));
  EXPECT_THROW(log.append({{"no", "type"}}), std::invalid_argument);
}

TEST(EventLog, StageRunWritesStartedThenFinished) {
  TempDir root;
  const std::string key = test::make_artifact(root.path(), "generate", "{seed: 1}");
  const auto lines = EventLog(log_path(root.path())).read();
  ASSERT_EQ(lines.size(), 2u);
  const auto& s = *lines[0].event;
  const auto& f = *lines[1].event;
  EXPECT_EQ(s["type"], "started");
  EXPECT_EQ(f["type"], "finished");
  EXPECT_EQ(s["run"], f["run"]);
  EXPECT_EQ(s["key"], key);
  EXPECT_EQ(f["key"], key);
  EXPECT_EQ(f["path"], "store/generate/" + key + ".h5");
  EXPECT_EQ(f["content_hash"],
            read_artifact(root / f["path"].get<std::string>()).provenance.content_hash);
  for (const char* field : {"stage", "algorithm_version", "input_keys", "parameters", "execution",
                            "git_commit", "git_dirty", "executable_sha256", "host", "pid", "time"})
    EXPECT_TRUE(s.contains(field)) << field;
}

struct Break {
  int rc;
  std::string subject, message;
  std::size_t line;
};

Break audit_chain(const fs::path& root) {
  int rc = 0;
  const auto report = test::audit_json(root, "--all", &rc);
  const auto f = test::findings(report, "log_chain");
  EXPECT_EQ(f.size(), 1u) << report.dump(2);  // only the first broken link
  if (f.empty()) return {rc, "", "", 0};
  const std::string subject = f[0]["subject"];
  const std::size_t line = std::stoul(subject.substr(subject.rfind(':') + 1));
  return {rc, subject, f[0]["message"], line};
}

TEST(EventLog, AnEditedLineBreaksTheNextLink) {
  TempDir root;
  make_log(root.path(), 5);  // 10 lines
  const fs::path file = log_path(root.path());
  auto lines = test::read_lines(file);
  lines[3] =
      std::regex_replace(lines[3], std::regex("\"stage\":\"generate\""), "\"stage\":\"generatf\"");
  ASSERT_NE(lines[3], test::read_lines(file)[3]);
  test::write_lines(file, lines);
  const Break b = audit_chain(root.path());
  EXPECT_EQ(b.rc, 1);
  EXPECT_EQ(b.line, 5u);  // line 4 was edited: line 5's prev no longer matches
  EXPECT_NE(b.message.find("SHA-256 of line 4"), std::string::npos) << b.message;
  const auto text = test::audit(root.path(), "--all");
  EXPECT_NE(text.out.find("events.jsonl:5"), std::string::npos) << text.out;
}

TEST(EventLog, ADeletedLineIsTheFirstBrokenLink) {
  TempDir root;
  make_log(root.path(), 5);
  const fs::path file = log_path(root.path());
  auto lines = test::read_lines(file);
  lines.erase(lines.begin() + 3);  // line 4
  test::write_lines(file, lines);
  const Break b = audit_chain(root.path());
  EXPECT_EQ(b.rc, 1);
  EXPECT_EQ(b.line, 4u);
  EXPECT_NE(b.message.find("sequence number 5 where 4 was expected"), std::string::npos)
      << b.message;
}

TEST(EventLog, SwappedLinesAreTheFirstBrokenLink) {
  TempDir root;
  make_log(root.path(), 5);
  const fs::path file = log_path(root.path());
  auto lines = test::read_lines(file);
  std::swap(lines[5], lines[6]);  // lines 6 and 7
  test::write_lines(file, lines);
  const Break b = audit_chain(root.path());
  EXPECT_EQ(b.rc, 1);
  EXPECT_EQ(b.line, 6u);
}

TEST(EventLog, ATornLastLineIsReportedAndBlocksAppends) {
  TempDir root;
  make_log(root.path(), 2);
  const fs::path file = log_path(root.path());
  const auto size = fs::file_size(file);
  fs::resize_file(file, size - 10);
  const Break b = audit_chain(root.path());
  EXPECT_EQ(b.rc, 1);
  EXPECT_EQ(b.line, 4u);
  EXPECT_THROW(EventLog(file).append({{"type", "rendered"}}), std::runtime_error);
}

// A reader polling the log while a stage appends (the Slurm test's wait for a find_phic to
// start) read a line half written, once, on a clean-clone CI run: read() must wait for the
// writer's lock rather than return the half line as a torn tail.
TEST(EventLog, AReadDuringAnAppendWaitsForTheWholeLine) {
  TempDir root;
  make_log(root.path(), 1);
  const fs::path file = log_path(root.path());
  const std::size_t lines_before = EventLog(file).read().size();

  const int fd = open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);  // as append() holds it
  const std::string line = R"({"type":"rendered","half":"one","other":"half"})";
  const std::size_t half = line.size() / 2;
  ASSERT_EQ(write(fd, line.data(), half), static_cast<ssize_t>(half));

  bool torn = true;
  std::vector<EventLog::Line> seen;
  std::thread reader([&] { seen = EventLog(file).read(&torn); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the reader is at the lock
  const std::string rest = line.substr(half) + "\n";
  ASSERT_EQ(write(fd, rest.data(), rest.size()), static_cast<ssize_t>(rest.size()));
  flock(fd, LOCK_UN);
  close(fd);
  reader.join();

  EXPECT_FALSE(torn) << "the reader saw the line half written";
  ASSERT_EQ(seen.size(), lines_before + 1);
  EXPECT_EQ(seen.back().text, line);
}

TEST(EventLog, ALogThatIsNotARegularFileIsRefusedWithoutHanging) {
  // A fifo used to hang the audit (a plain open waits for a writer); a folder is refused too.
  for (const bool fifo : {true, false}) {
    TempDir root;
    const fs::path file = log_path(root.path());
    fs::create_directories(file.parent_path());
    if (fifo) ASSERT_EQ(mkfifo(file.c_str(), 0644), 0);
    else fs::create_directory(file);
    const std::string kind = fifo ? "the event log is a fifo" : "the event log is a folder";
    try {
      EventLog(file).read();
      ADD_FAILURE() << "read " << kind;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(kind + ", not a regular file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(EventLog(file).append({{"type", "rendered"}}), std::runtime_error);
    const auto r = test::audit(root.path(), "--all");
    EXPECT_NE(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find(kind), std::string::npos) << r.out;
  }
}

TEST(EventLog, UntouchedLogAudits) {
  TempDir root;
  make_log(root.path(), 3);
  const auto r = test::audit(root.path(), "--all");
  EXPECT_EQ(r.rc, 0) << r.out;
}

// Test 5: 4 processes append 500 events each, all at once.
TEST(EventLog, FourConcurrentWritersKeepTheChain) {
  TempDir root;
  const fs::path file = log_path(root.path());
  const fs::path go = root / "go";
  std::vector<FILE*> writers;
  for (int w = 0; w < 4; ++w) {
    const std::string cmd = std::string(FJ_WRITER_EXE) + " append " + test::quote(file.string()) +
                            " 500 w" + std::to_string(w) + " " + test::quote(go.string());
    writers.push_back(popen(cmd.c_str(), "r"));
    ASSERT_NE(writers.back(), nullptr);
  }
  test::write_file(go, "");  // all four start together
  for (FILE* p : writers) EXPECT_EQ(pclose(p), 0);

  bool torn = true;
  const auto lines = EventLog(file).read(&torn);
  EXPECT_FALSE(torn);
  ASSERT_EQ(lines.size(), 2000u);
  std::map<std::string, int> next;  // per writer, the n expected next: its own order is kept
  std::size_t switches = 0;
  for (const auto& line : lines) {
    ASSERT_TRUE(line.event) << "torn line " << line.number << ": " << line.text;
    const std::string w = (*line.event)["writer"];
    EXPECT_EQ((*line.event)["n"], next[w]++);
    if (line.number > 1 && (*lines[line.number - 2].event)["writer"] != w) ++switches;
  }
  for (const auto& [w, n] : next) EXPECT_EQ(n, 500) << w;
  EXPECT_FALSE(check_chain(lines, torn));
  EXPECT_GT(switches, 3u) << "the writers did not overlap; the test proved nothing";
  const auto r = test::audit(root.path(), "--all");
  EXPECT_EQ(r.rc, 0) << r.out;
}

}  // namespace
}  // namespace fj::store
