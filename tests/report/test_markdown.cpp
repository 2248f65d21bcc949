// The Markdown table and page.

#include <gtest/gtest.h>

#include "report/Markdown.h"

namespace fj::report {
namespace {

TEST(Markdown, TableEscapesPipesAndPadsShortRows) {
  const std::string t = table({"a", "b"}, {{"x|y", "1"}, {"z"}});
  EXPECT_EQ(t, "| a | b |\n|---|---|\n| x\\|y | 1 |\n| z |   |\n");
}

TEST(Markdown, PageHasHeaderTablesAndKeys) {
  ClaimRow r{"[4] b1", "1.00 ± 0.02", "1.01 ± 0.01", reproduced("0.4 sigma"), "fit_scaling",
             {std::string(64, 'f')}, ""};
  const std::string page = render({"smoke", "2026-01-01", "64", "abc", 1}, {r}, {});
  EXPECT_NE(page.find("preset: smoke"), std::string::npos);
  EXPECT_NE(page.find("| [4] b1 | 1.00 ± 0.02 | 1.01 ± 0.01 | reproduced (0.4 sigma) | as the paper |"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("| `coverage` | 0.9545 |"), std::string::npos) << "the thresholds table";
  EXPECT_NE(page.find("`ffffffffffff`"), std::string::npos);
  EXPECT_EQ(page.find(std::string(13, 'f')), std::string::npos);
  EXPECT_NE(page.find("Not run in this preset"), std::string::npos);
}

}  // namespace
}  // namespace fj::report
