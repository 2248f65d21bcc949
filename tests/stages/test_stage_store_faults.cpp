// The stages against faults of the store around them (issue 12): --out onto something that is
// not an artifact of the same key (point 3), a full disk (point 4), and an --in artifact from
// outside the store (point 7). Refusals exit 2 and write nothing: no log line, no temporary.

#include "common/Skip.h"
#include <sys/stat.h>

#include "StageTestUtil.h"
#include "common/TinyDisk.h"
#include "store/Artifact.h"
#include "store/EventLog.h"
#include "store/StorePaths.h"

namespace fj::stages::test {
namespace {

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t log_lines(const fs::path& root) {
  return read_lines(store::log_path(root)).size();
}

// Files in `dir` whose name holds ".tmp".
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos)
      out.push_back(e.path().string());
  return out;
}

RunResult generate(const fs::path& root, const std::string& seed, const std::string& out = "") {
  std::vector<std::string> args = {"--seed", seed};
  if (!out.empty()) args.insert(args.end(), {"--out", out});
  return stage(FJ_GENERATE_EXE, root, args);
}

TEST(StageStoreFaults, OutRefusesWhatIsNotAnArtifactOfTheSameKey) {
  TempDir dir;
  const fs::path root = dir.root();
  const fs::path place = dir / "place";
  fs::create_directories(place);
  // A params file, a folder, a fifo, a link to a device, a link to nowhere, a missing folder.
  const fs::path text = place / "x.yaml";
  { std::ofstream(text) << "generate:\n  N: 64\n"; }
  const fs::path folder = place / "folder";
  fs::create_directory(folder);
  const fs::path fifo = place / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const fs::path device_link = place / "null.h5";
  fs::create_symlink("/dev/null", device_link);
  const fs::path dangling = place / "dangling.h5";
  fs::create_symlink(place / "nowhere", dangling);
  struct Case {
    fs::path out;
    std::string why;
  };
  const std::vector<Case> cases = {{text, "not an artifact"},
                                   {folder, "a folder"},
                                   {fifo, "a fifo"},
                                   {device_link, "a character device"},
                                   {dangling, "dangling"},
                                   {place / "no" / "such.h5", "no folder"},
                                   {place.string() + "/", "names a folder"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.out.string());
    const RunResult r = generate(root, "1", c.out.string());
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_NE(r.err.find(c.why), std::string::npos) << r.err;
    EXPECT_EQ(log_lines(root), 0u);  // refused before anything was logged
  }
  EXPECT_EQ(bytes_of(text), "generate:\n  N: 64\n");
  EXPECT_TRUE(fs::is_directory(folder));
  EXPECT_TRUE(fs::is_empty(folder));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(device_link));
  EXPECT_TRUE(temporaries(dir.path()).empty());

  // A new path, then the same key again onto it: fine. Another key onto it: refused.
  const fs::path copy = place / "gen.h5";
  const RunResult first = generate(root, "1", copy.string());
  ASSERT_EQ(first.rc, 0) << first.err;
  EXPECT_EQ(bytes_of(copy), bytes_of(first.path()));
  const RunResult again = generate(root, "1", copy.string());
  EXPECT_EQ(again.rc, 0) << again.err;
  const std::size_t lines = log_lines(root);
  const RunResult other = generate(root, "2", copy.string());
  EXPECT_EQ(other.rc, 2);
  EXPECT_NE(other.err.find("an artifact of another key"), std::string::npos) << other.err;
  EXPECT_EQ(log_lines(root), lines);
  EXPECT_EQ(store::stored_key(copy), store::read_artifact(first.path()).provenance.key);
  EXPECT_TRUE(temporaries(dir.path()).empty());

  // Into the store, under another key's name, a new name, or its own (through a link to the
  // store's folder): refused; the store is written only under each run's own key.
  const fs::path seed1 = first.path();
  const fs::path store_link = dir / "store-link";
  fs::create_directory_symlink(seed1.parent_path(), store_link);
  for (const fs::path& into : {seed1, seed1.parent_path() / "new.h5", store_link / "x.h5"}) {
    SCOPED_TRACE(into.string());
    const RunResult r = generate(root, "2", into.string());
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_NE(r.err.find("is inside the store"), std::string::npos) << r.err;
    EXPECT_EQ(log_lines(root), lines);
  }
  EXPECT_EQ(store::stored_key(seed1), store::read_artifact(first.path()).provenance.key);
  EXPECT_FALSE(fs::exists(seed1.parent_path() / "new.h5"));
  const RunResult audit = run(FJ_AUDIT_EXE, {"--root", root.string(), "--all"}, dir.path());
  EXPECT_EQ(audit.rc, 0) << "the store is as the runs left it\n" << audit.out;
}

// Issue 24: `report --out` and `convert to-lammps --out` overwrote any file (a params file, the
// event log, an artifact; as root a device node), exit 0. They replace only what they wrote.
TEST(StageStoreFaults, ReportAndConvertReplaceOnlyWhatTheyWrote) {
  TempDir dir;
  const fs::path root = dir.root();
  const RunResult gen = generate(root, "1");
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const fs::path place = dir / "place";
  fs::create_directories(place);
  const fs::path params = place / "x.yaml";
  { std::ofstream(params) << "generate:\n  N: 64\n"; }
  const fs::path log = store::log_path(root);
  const std::string log_before = bytes_of(log);
  const fs::path folder = place / "folder";
  fs::create_directory(folder);
  const fs::path device = place / "null";
  fs::create_symlink("/dev/null", device);
  for (const fs::path& target : {params, log, fs::path(gen.path()), folder, device}) {
    SCOPED_TRACE(target.string());
    const RunResult to = run(FJ_CONVERT_EXE, {"to-lammps", "--in", gen.path(), "--out", target.string()},
                             dir.path());
    EXPECT_EQ(to.rc, 2) << to.err;
    EXPECT_NE(to.err.find("--out " + target.string()), std::string::npos) << to.err;
    const RunResult rep = run(FJ_REPORT_EXE, {"--manifest", (place / "none.txt").string(), "--out",
                                              target.string(), "--root", root.string()},
                              dir.path());
    EXPECT_EQ(rep.rc, 2) << rep.err;
    EXPECT_NE(rep.err.find("--out " + target.string()), std::string::npos) << rep.err;
  }
  EXPECT_EQ(bytes_of(params), "generate:\n  N: 64\n");
  EXPECT_EQ(bytes_of(log), log_before);
  EXPECT_TRUE(fs::is_symlink(device));
  EXPECT_TRUE(temporaries(dir.path()).empty());
  const RunResult audit = run(FJ_AUDIT_EXE, {"--root", root.string(), "--all"}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out;

  // Its own file, again: replaced; the same file edited since: refused.
  const fs::path data = place / "pack.data";
  for (int k = 0; k < 2; ++k) {
    const RunResult to = run(FJ_CONVERT_EXE, {"to-lammps", "--in", gen.path(), "--out", data.string()},
                             dir.path());
    EXPECT_EQ(to.rc, 0) << to.err;
  }
  { std::ofstream(data, std::ios::app) << "# mine\n"; }
  const RunResult edited = run(FJ_CONVERT_EXE, {"to-lammps", "--in", gen.path(), "--out", data.string()},
                               dir.path());
  EXPECT_EQ(edited.rc, 2) << edited.err;
  EXPECT_NE(edited.err.find("or it was changed since"), std::string::npos) << edited.err;
}

TEST(StageStoreFaults, AnInputFromOutsideTheStoreIsRefusedUnlessTheStoreHoldsItsKey) {
  TempDir dir;
  const fs::path home = dir / "home" / "results";
  const fs::path fresh = dir / "fresh" / "results";
  fs::create_directories(home.parent_path());  // the stages' scratch folders
  fs::create_directories(fresh.parent_path());
  const RunResult gen = generate(home, "1");
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::string key = store::read_artifact(gen.path()).provenance.key;
  const fs::path elsewhere = dir / "other" / "place" / (key + ".h5");
  fs::create_directories(elsewhere.parent_path());
  fs::copy_file(gen.path(), elsewhere);

  // Another store does not hold it: refused, with the reason, before anything is logged.
  const RunResult refused =
      stage(FJ_COMPRESS_EXE, fresh, {"--in", elsewhere.string(), "--mu", "0.01"});
  EXPECT_EQ(refused.rc, 2) << refused.err;
  EXPECT_NE(refused.err.find("outside the store"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(key), std::string::npos) << refused.err;
  EXPECT_EQ(log_lines(fresh), 0u);
  EXPECT_FALSE(fs::exists(store::store_dir(fresh) / "compress"));

  // Its own store holds the key: the store's artifact is used and the audit passes.
  const RunResult accepted =
      stage(FJ_COMPRESS_EXE, home, {"--in", elsewhere.string(), "--mu", "0.01"});
  ASSERT_EQ(accepted.rc, 0) << accepted.err;
  EXPECT_EQ(store::read_artifact(accepted.path()).provenance.input_keys,
            std::vector<std::string>{key});
  const RunResult audit = run(FJ_AUDIT_EXE, {"--root", home.string(), "--all"}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out;
}

TEST(StageStoreFaults, AFullDiskFailsTheStageCleanlyAndARerunHeals) {
  test_support::TinyDisk disk(1024 * 1024);
  if (!disk.mounted()) FJ_SKIP_UNLESS_CI("needs root to mount a tmpfs");
  TempDir scratch;  // stderr and the audit's output stay off the full disk
  const fs::path root = disk.path() / "results";
  auto generate_on_disk = [&](const std::string& seed) {
    return run(FJ_GENERATE_EXE,
               {"--params", FJ_SMOKE_PARAMS, "--root", root.string(), "--threads", "1", "--seed",
                seed},
               scratch.path());
  };
  // The size of one artifact, then a disk with room for the log but not for an artifact.
  const RunResult sized = generate_on_disk("1");
  ASSERT_EQ(sized.rc, 0) << sized.err;
  const std::uint64_t size = fs::file_size(sized.path());
  disk.fill_leaving(size / 2);
  const std::size_t lines = log_lines(root);

  const RunResult full = generate_on_disk("2");
  EXPECT_EQ(full.rc, 1) << "a crash gives -1 or 139: " << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_TRUE(temporaries(root).empty());
  std::size_t artifacts = 0;
  for (const auto& e : fs::directory_iterator(store::store_dir(root) / "generate"))
    artifacts += e.path().extension() == ".h5";
  EXPECT_EQ(artifacts, 1u);  // only the first
  bool torn = true;
  const auto after = store::EventLog(store::log_path(root)).read(&torn);
  EXPECT_FALSE(torn);
  EXPECT_FALSE(store::check_chain(after, torn));
  EXPECT_EQ(after.size(), lines + 2);  // started, failed
  EXPECT_EQ((*after.back().event)["type"], "failed");

  // A disk with no room at all (a new log needs a page): the `started` append fails whole and
  // the log stays empty.
  const fs::path other = disk.path() / "other";
  fs::create_directories(other);
  disk.fill_leaving(0);
  const RunResult no_room =
      run(FJ_GENERATE_EXE,
          {"--params", FJ_SMOKE_PARAMS, "--root", other.string(), "--threads", "1", "--seed", "3"},
          scratch.path());
  EXPECT_EQ(no_room.rc, 1) << no_room.err;
  EXPECT_NE(no_room.err.find("event log"), std::string::npos) << no_room.err;
  EXPECT_NE(no_room.err.find("nothing was appended"), std::string::npos) << no_room.err;
  EXPECT_EQ(bytes_of(store::log_path(other)), "");

  // Space again: the same run succeeds and the store audits clean.
  disk.remove_filler();
  const RunResult healed = generate_on_disk("2");
  EXPECT_EQ(healed.rc, 0) << healed.err;
  const RunResult audit = run(FJ_AUDIT_EXE, {"--root", root.string(), "--all"}, scratch.path());
  EXPECT_EQ(audit.rc, 0) << audit.out;
}

}  // namespace
}  // namespace fj::stages::test
