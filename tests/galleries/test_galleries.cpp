// Every committed gallery is what today's code gives from its own tables (issue 37: a gallery
// that cannot go stale unnoticed). The report is rendered again from the gallery's
// data/report/*.tsv by `report --from-tables`, and every PNG is drawn again by its script
// (figures/<name>.gp) from the gallery's data/<name>/; both must equal the committed bytes. A
// change of the report's rules or of a figure script that moves a committed gallery fails here
// until the gallery is made again (`make gallery`, README). The tables themselves come from the
// store, which a gallery does not hold: what builds them (the stages, the table builders) is
// checked by the suites of those parts, not here. A gallery kept stale on purpose says so in a
// STALE file (below); it is then reported, not compared.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/RunExecutable.h"
#include "common/TempDir.h"
#include "figures/Gnuplot.h"

namespace fs = std::filesystem;
using fj::test_support::TempDir;

namespace {

const fs::path kFigures = FJ_FIGURES_DIR;

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The committed galleries: figures/gallery*/ (the quick one, gallery-n4000, gallery-rest-limit).
std::vector<std::string> galleries() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kFigures))
    if (e.is_directory() && e.path().filename().string().rfind("gallery", 0) == 0)
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The PNGs of a gallery whose data tables it holds (a figure of the pipeline's scripts).
std::vector<std::string> figures_of(const fs::path& gallery) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(gallery))
    if (e.path().extension() == ".png") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A gallery made before its tables existed, or by code since moved, may be kept only with a
// STALE file saying so (the commit that made it and what would make it again): the test then
// says so loudly instead of comparing, and the README says the same. Nothing else skips.
std::string stale_note(const fs::path& gallery) {
  const fs::path f = gallery / "STALE";
  return fs::is_regular_file(f) ? bytes_of(f) : std::string();
}

class Galleries : public ::testing::TestWithParam<std::string> {};

TEST_P(Galleries, AStaleGallerySaysWhatMakesItAgain) {
  const std::string note = stale_note(kFigures / GetParam());
  if (note.empty()) GTEST_SKIP() << GetParam() << " is not marked stale";
  EXPECT_NE(note.find(" gallery PRESET="), std::string::npos)
      << GetParam() << "/STALE must say the command that makes it again:\n" << note;
  EXPECT_NE(note.find("made by "), std::string::npos)
      << GetParam() << "/STALE must name the commit that made it:\n" << note;
}

TEST_P(Galleries, TheReportIsWhatItsTablesGiveUnderTodaysRules) {
  const fs::path gallery = kFigures / GetParam();
  if (const std::string note = stale_note(gallery); !note.empty())
    GTEST_SKIP() << GetParam() << " IS STALE (not compared): " << note;
  if (!fs::exists(gallery / "report.md")) GTEST_SKIP() << GetParam() << " holds no report";
  ASSERT_TRUE(fs::is_directory(gallery / "data" / "report"))
      << GetParam() << "/report.md has no tables (data/report/*.tsv) to render it again from: "
      << "make the gallery again (make gallery)";
  TempDir tmp;
  const fs::path out = tmp / "report.md";
  const auto r = fj::test_support::run(
      FJ_REPORT_EXE, {"--from-tables", (gallery / "data" / "report").string(), "--out", out.string()},
      tmp.path());
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(bytes_of(out) == bytes_of(gallery / "report.md"))
      << GetParam() << "/report.md is not what today's report code gives from its tables: "
      << "diff " << out << " " << gallery / "report.md"
      << " (the rules moved since the gallery was made: make it again, or render its report "
      << "with report --from-tables and commit it)";
}

TEST_P(Galleries, EveryFigureIsWhatItsScriptDrawsFromItsTables) {
  const fs::path gallery = kFigures / GetParam();
  if (const std::string note = stale_note(gallery); !note.empty())
    GTEST_SKIP() << GetParam() << " IS STALE (not compared): " << note;
  const std::vector<std::string> names = figures_of(gallery);
  ASSERT_FALSE(names.empty()) << GetParam() << " holds no PNG";
  TempDir tmp;
  for (const std::string& name : names) {
    const fs::path script = kFigures / (name + ".gp");
    ASSERT_TRUE(fs::is_regular_file(script)) << GetParam() << "/" << name << ".png: no script " << script;
    ASSERT_TRUE(fs::is_directory(gallery / "data" / name))
        << GetParam() << "/" << name << ".png has no data tables to draw it again from";
    const fs::path out = tmp / (name + ".png");
    fj::figures::run_gnuplot({script, gallery / "data" / name, out, "png"});
    EXPECT_TRUE(bytes_of(out) == bytes_of(gallery / (name + ".png")))
        << GetParam() << "/" << name << ".png is not what " << script.filename().string()
        << " draws from its tables today (compare " << out << "): make the gallery again";
  }
}

INSTANTIATE_TEST_SUITE_P(Committed, Galleries, ::testing::ValuesIn(galleries()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
