// Coordination number with iterative rattler removal (SPEC §4).

#include <gtest/gtest.h>

#include "dem/Observables.h"

namespace fj::dem {
namespace {

TEST(Coordination, IterativeRattlerRemoval) {
  // A triangle 0-1-2, a square 3-4-5-6 with both diagonals (K4), a chain 7-8 hanging off 0,
  // and a lonely disk 9.
  const std::vector<Contact> c = {{0, 1, 0}, {1, 2, 0}, {0, 2, 0}, {3, 4, 0}, {4, 5, 0},
                                  {5, 6, 0}, {3, 6, 0}, {3, 5, 0}, {4, 6, 0}, {0, 7, 0},
                                  {7, 8, 0}};
  const Coordination frictional = coordination(10, c, true);
  // Fewer than 2: 8 goes, then 7 (one contact left), then nothing else; 9 too.
  EXPECT_EQ(frictional.rattlers, 3u);
  EXPECT_DOUBLE_EQ(frictional.without_rattlers, 2.0 * 9 / 7);
  EXPECT_DOUBLE_EQ(frictional.raw, 2.0 * 11 / 10);
  const Coordination frictionless = coordination(10, c, false);
  // Fewer than 3: everything but the K4 goes, iteratively (0 has 3 contacts until 7 goes).
  EXPECT_EQ(frictionless.rattlers, 6u);
  EXPECT_DOUBLE_EQ(frictionless.without_rattlers, 3.0);
}

TEST(Coordination, NothingLeftGivesZero) {
  const Coordination z = coordination(3, {{0, 1, 0}}, true);
  EXPECT_EQ(z.rattlers, 3u);
  EXPECT_EQ(z.without_rattlers, 0.0);
}

}  // namespace
}  // namespace fj::dem
