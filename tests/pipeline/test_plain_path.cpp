// The one plain-path rule (pipeline/paths/PlainPath.h): what a gnuplot command and a make rule may hold
// unquoted, and, for make targets, no ".." (a/../b and b would be two targets).

#include <gtest/gtest.h>

#include "pipeline/paths/PlainPath.h"

namespace fj::pipeline {
namespace {

TEST(PlainPath, OnlyTheSafeCharactersAndForMakeNoDotDot) {
  for (const char* ok : {"results/store", "figures/fig1.gp", "a_b-c.d/e", "/tmp/x"}) {
    EXPECT_TRUE(is_plain_path(ok)) << ok;
    EXPECT_TRUE(is_plain_canonical_path(ok)) << ok;
  }
  for (const char* bad : {"", "a b", "a;b", "a$b", "a'b", "a\"b", "x\ny", "r\xe9sults"}) {
    EXPECT_FALSE(is_plain_path(bad)) << bad;
    EXPECT_FALSE(is_plain_canonical_path(bad)) << bad;
  }
  EXPECT_TRUE(is_plain_path("../figures/fig1.gp")) << "gnuplot may go up";
  EXPECT_FALSE(is_plain_canonical_path("../figures")) << "a make target may not";
  EXPECT_FALSE(is_plain_canonical_path("results/../results/store"));
  EXPECT_TRUE(is_plain_canonical_path("results/..x/store")) << "only the component '..'";
}

}  // namespace
}  // namespace fj::pipeline
