// The writer of the files made for people (pipeline/files/ProductFiles.h): what it may replace, and
// that a crash between recording a new file and putting it in place leaves either file its own.

#include <gtest/gtest.h>

#include <fstream>

#include "common/TempDir.h"
#include "pipeline/files/ProductFiles.h"
#include "pipeline/cli/InputError.h"
#include "store/AtomicFile.h"
#include "store/Sha256.h"

namespace fj::pipeline {
namespace {

namespace fs = std::filesystem;
using fj::test_support::TempDir;

TEST(ProductFiles, ReplacesOnlyItsOwnFilesAsTheyWereWritten) {
  TempDir dir;
  const fs::path file = dir / "report.md";
  ProductFiles p = ProductFiles::beside(file);
  p.write(file, "first\n", "--out");
  EXPECT_TRUE(ProductFiles::beside(file).owns(file)) << "the ledger is saved";
  ProductFiles::beside(file).write(file, "second\n", "--out");
  EXPECT_EQ(store::read_file(file), "second\n");
  { std::ofstream(file, std::ios::app) << "a reader's edit\n"; }
  EXPECT_FALSE(ProductFiles::beside(file).owns(file));
  EXPECT_THROW(ProductFiles::beside(file).write(file, "third\n", "--out"), InputError);
  EXPECT_EQ(store::read_file(file), "second\na reader's edit\n");
  const fs::path other = dir / "notes.md";
  { std::ofstream(other) << "mine\n"; }
  EXPECT_THROW(ProductFiles::beside(other).check_writable(other, "--out"), InputError);
}

TEST(ProductFiles, ACrashMidReplacementLeavesEitherFileItsOwn) {
  // The state a crash between the ledger's save and the rename leaves: both hashes recorded.
  TempDir dir;
  const fs::path file = dir / "fig1.png", ledger = dir / ".sha256";
  store::write_file_atomically(ledger, store::Sha256::of("old") + "  fig1.png\n" +
                                           store::Sha256::of("new") + "  fig1.png\n");
  for (const char* bytes : {"old", "new"}) {
    store::write_file_atomically(file, bytes);
    EXPECT_TRUE(ProductFiles(ledger).owns(file)) << bytes;
  }
  store::write_file_atomically(file, "neither");
  EXPECT_FALSE(ProductFiles(ledger).owns(file));
  store::write_file_atomically(file, "new");
  ProductFiles(ledger).write(file, "newer", "--out-dir");  // and the next write drops the rest
  EXPECT_EQ(store::read_file(ledger), store::Sha256::of("newer") + "  fig1.png\n");
}

}  // namespace
}  // namespace fj::pipeline
