// The finite-size points: phi_c's mean and standard error over the samples of the same (N, mu),
// the fit's numbers passed through, ascending in N then mu.

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/FiniteSize.h"

namespace fj::analysis {
namespace {

TEST(FiniteSize, PhiCIsTheMeanAndStandardErrorOfTheSamePointsSamples) {
  const std::vector<SizeSample> samples = {
      {4000, 0.01, 0.8400}, {500, 0.01, 0.830}, {4000, 0.01, 0.8420}, {500, 0.01, 0.834},
      {500, 1.0, 0.800},    {4000, 1.0, 0.8100}};
  const std::vector<SizeFit> fits = {{4000, 0.01, 3.9, 0.1, 0.05, 0.01, 0.5, 0.05, true},
                                     {500, 1.0, 3.1, 0.2, 0.01, 0.01, 0.4, 0.1, false},
                                     {500, 0.01, 3.8, 0.1, 0.04, 0.02, 0.6, 0.1, true}};
  const auto p = finite_size_points(samples, fits);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].n, 500);
  EXPECT_EQ(p[0].mu, 0.01);
  EXPECT_EQ(p[1].n, 500);
  EXPECT_EQ(p[1].mu, 1.0);
  EXPECT_EQ(p[2].n, 4000);
  // Two samples 0.830, 0.834: mean 0.832, standard deviation 0.004 / sqrt 2, error 0.002.
  EXPECT_NEAR(p[0].phi_c, 0.832, 1e-15);
  EXPECT_NEAR(p[0].phi_c_error, 0.002, 1e-15);
  EXPECT_EQ(p[0].samples, 2u);
  EXPECT_NEAR(p[2].phi_c, 0.841, 1e-15);
  EXPECT_NEAR(p[2].phi_c_error, 0.001, 1e-15);
  // One sample: its value, no error.
  EXPECT_EQ(p[1].samples, 1u);
  EXPECT_EQ(p[1].phi_c, 0.800);
  EXPECT_TRUE(std::isnan(p[1].phi_c_error));
  EXPECT_FALSE(p[1].converged);
  EXPECT_EQ(p[2].g0, 0.05);
  EXPECT_EQ(p[2].a_error, 0.05);
  EXPECT_EQ(p[0].z0, 3.8);
}

TEST(FiniteSize, AFitWithoutSamplesHasNoPhiC) {
  const auto p = finite_size_points({{1000, 0.1, 0.83}}, {{1000, 0.01, 3.9, 0.1, 0.05, 0.01, 0.5, 0.05, true}});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].samples, 0u);
  EXPECT_TRUE(std::isnan(p[0].phi_c));
}

}  // namespace
}  // namespace fj::analysis
