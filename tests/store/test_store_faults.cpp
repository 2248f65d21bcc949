// Faults of stored artifacts the audit must catch (issue 12, points 5 and 8): bytes appended
// after an artifact's HDF5 end, an artifact replaced by a symbolic link, and a byte flipped in
// its provenance (git commit, host, compiler, executable hash), which the content hash does not
// cover on purpose.

#include <gtest/gtest.h>

#include "TestUtil.h"
#include "store/BuildInfo.h"
#include "store/Artifact.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Messages of one check's findings about `file`.
std::vector<std::string> messages(const nlohmann::json& report, const std::string& check,
                                  const fs::path& file) {
  std::vector<std::string> out;
  for (const auto& f : test::findings(report, check))
    if (f["subject"] == file.string()) out.push_back(f["message"]);
  return out;
}

TEST(StoreFaults, BytesAppendedAfterTheHdf5EndAreCaught) {
  TempDir root;
  const std::string key = test::make_artifact(root.path(), "generate", "{seed: 1}");
  const fs::path file = artifact_path(root.path(), "generate", key);
  ASSERT_EQ(test::audit(root.path(), "--all").rc, 0);
  const Artifact clean = load_artifact(file);
  EXPECT_EQ(clean.file_size, clean.hdf5_end);  // what write_artifact leaves
  {
    std::ofstream out(file, std::ios::binary | std::ios::app);
    out << "appended";
  }
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  const auto m = messages(report, "artifact_modified", file);
  ASSERT_EQ(m.size(), 1u) << report.dump(2);
  EXPECT_NE(m[0].find("8 bytes after the HDF5 end of file"), std::string::npos) << m[0];
  EXPECT_THROW(read_artifact(file), ArtifactError);  // and the stages refuse it as input
}

TEST(StoreFaults, AnArtifactReplacedByASymlinkIsCaught) {
  TempDir root;
  const std::string a = test::make_artifact(root.path(), "generate", "{seed: 1}");
  const std::string b = test::make_artifact(root.path(), "generate", "{seed: 2}");
  const fs::path file_a = artifact_path(root.path(), "generate", a);
  const fs::path file_b = artifact_path(root.path(), "generate", b);
  // a: moved out of the store and linked back (it verifies through the link);
  // b: replaced by a link to a folder.
  const fs::path elsewhere = root / "elsewhere.h5";
  fs::rename(file_a, elsewhere);
  fs::create_symlink(elsewhere, file_a);
  fs::remove(file_b);
  fs::create_directory_symlink(root.path(), file_b);
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  for (const auto& file : {file_a, file_b}) {
    const auto m = messages(report, "artifact_symlink", file);
    ASSERT_EQ(m.size(), 1u) << file << report.dump(2);
    EXPECT_NE(m[0].find("a symbolic link to"), std::string::npos);
  }
  // The lineage of the key says so too.
  const auto lineage = test::audit_json(root.path(), a, &rc);
  EXPECT_EQ(rc, 1);
  EXPECT_EQ(messages(lineage, "artifact_symlink", file_a).size(), 1u) << lineage.dump(2);
}

// Flips one character of the only occurrence of `text` in the file.
void forge(const fs::path& file, const std::string& text) {
  const std::string bytes = bytes_of(file);
  const auto at = bytes.find(text);
  ASSERT_NE(at, std::string::npos) << text;
  ASSERT_EQ(bytes.find(text, at + 1), std::string::npos) << "not unique: " << text;
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  io.seekp(static_cast<std::streamoff>(at));
  const char c = text[0] == 'a' ? 'b' : 'a';
  io.write(&c, 1);
  ASSERT_TRUE(io);
}

TEST(StoreFaults, AForgedProvenanceIsCaughtAndTheContentHashIsUntouched) {
  TempDir root;
  unsigned seed = 1;
  for (const std::string field : {"git_commit", "host", "compiler", "executable_sha256"}) {
    SCOPED_TRACE(field);
    const std::string key = test::make_artifact(
        root.path(), "generate", "{seed: " + std::to_string(seed) + "}", {}, seed);
    ++seed;
    const fs::path file = artifact_path(root.path(), "generate", key);
    const Artifact before = read_artifact(file);
    const Provenance& p = before.provenance;
    const std::string value = field == "git_commit"          ? p.git_commit
                              : field == "host"              ? p.host
                              : field == "compiler"          ? p.compiler
                                                             : p.executable_sha256;
    forge(file, value);
    const Artifact after = read_artifact(file);  // still verifies: provenance is not content
    EXPECT_EQ(after.provenance.content_hash, p.content_hash);
    EXPECT_NE(field == "git_commit"  ? after.provenance.git_commit
              : field == "host"      ? after.provenance.host
              : field == "compiler"  ? after.provenance.compiler
                                     : after.provenance.executable_sha256,
              value);
    int rc = 0;
    const auto report = test::audit_json(root.path(), "--all", &rc);
    EXPECT_EQ(rc, 1);
    const auto m = messages(report, "provenance_differs_from_log", file);
    ASSERT_EQ(m.size(), 1u) << report.dump(2);
    // The fields the started event repeats are named; the compiler is caught by the hash.
    const std::string named = field == "compiler" ? "compiler, flags" : field;
    EXPECT_NE(m[0].find(named), std::string::npos) << m[0];
    fs::remove(file);  // the next field on a clean store
  }
}

}  // namespace
}  // namespace fj::store

namespace fj::store {
namespace {

// A stage whose binary was rebuilt while it ran recorded "<path> (deleted)" (older builds read
// /proc/self/exe again at the end): the same executable as its `started` event's, not a forgery.
TEST(StoreFaults, AnExecutableReplacedWhileItRanIsTheSameExecutable) {
  EXPECT_TRUE(same_executable("/b/bin/compress", "/b/bin/compress"));
  EXPECT_TRUE(same_executable("/b/bin/compress", "/b/bin/compress (deleted)"));
  EXPECT_FALSE(same_executable("/b/bin/compress", "/b/bin/shear"));
  EXPECT_FALSE(same_executable("/b/bin/compress (deleted)", "/b/bin/compress"));
  EXPECT_EQ(executable_path(), executable_path());  // read once
}

}  // namespace
}  // namespace fj::store
