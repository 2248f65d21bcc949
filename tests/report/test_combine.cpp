// The report's one rule for combining measurements of one quantity (report/Combine.h), against
// hand-computed values, and on the case of issue 37: two parts 4σ apart, which claim 6 (a
// weighted mean without scaling) called reproduced and claim 7's rule would not.

#include <gtest/gtest.h>

#include <cmath>

#include "report/Combine.h"

namespace fj::report {
namespace {

TEST(Combine, ConsistentPartsGiveTheWeightedMeanAndItsError) {
  // 1 ± 0.1 and 1.1 ± 0.2: weights 100 and 25; mean (100 + 27.5) / 125 = 1.02; error
  // 1/sqrt(125); chi2 = 0.02^2 / 0.01 + 0.08^2 / 0.04 = 0.2 < 1: not scaled.
  const Combined c = combine({{1.0, 0.1, INFINITY}, {1.1, 0.2, INFINITY}});
  EXPECT_NEAR(c.estimate.value, 1.02, 1e-12);
  EXPECT_NEAR(c.estimate.error, 1.0 / std::sqrt(125.0), 1e-12);
  EXPECT_NEAR(c.chi2, 0.2, 1e-12);
  EXPECT_FALSE(c.scaled);
  EXPECT_TRUE(std::isinf(c.estimate.dof));
  EXPECT_EQ(c.used, 2u);
}

TEST(Combine, TheDofOfAMeanOfFewPointFitsIsWelchSatterthwaites) {
  // Two equal parts of dof 2 each: each contributes half the variance; dof = var^2 /
  // (2 (var/2)^2 / 2) = 4.
  const Combined c = combine({{1.0, 0.1, 2.0}, {1.0, 0.1, 2.0}});
  EXPECT_NEAR(c.estimate.dof, 4.0, 1e-9);
  // One part dominating: the dof is nearly its own.
  const Combined d = combine({{1.0, 0.01, 3.0}, {1.0, 1.0, 3.0}});
  EXPECT_NEAR(d.estimate.dof, 3.0, 1e-3);
}

TEST(Combine, PartsThatDisagreeScaleTheErrorAndLeaveNMinusOneDof) {
  // Claim 6 of the n4000 gallery: 1.348 ± 0.091 and 0.972 ± 0.0082.
  const Combined c = combine({{1.348, 0.091, 2.0}, {0.972, 0.0082, 2.0}});
  const double w1 = 1 / (0.091 * 0.091), w2 = 1 / (0.0082 * 0.0082);
  const double mean = (w1 * 1.348 + w2 * 0.972) / (w1 + w2);
  const double chi2 = w1 * (1.348 - mean) * (1.348 - mean) + w2 * (0.972 - mean) * (0.972 - mean);
  EXPECT_NEAR(c.estimate.value, mean, 1e-12);
  EXPECT_NEAR(c.chi2, chi2, 1e-9);
  EXPECT_GT(c.chi2, 16.0);
  EXPECT_TRUE(c.scaled);
  EXPECT_NEAR(c.estimate.error, std::sqrt(chi2 / (w1 + w2)), 1e-12);
  EXPECT_EQ(c.estimate.dof, 1.0);
  // Under this rule the slope is not resolved against 1 ± 0.1: a 2σ interval at dof 1 is
  // 13.97 errors wide on each side. The unscaled mean (error 0.0082) would have read reproduced.
  EXPECT_EQ(judge(c.estimate, band_pm(1.0, 0.1)).outcome, Outcome::kNotResolved);
  EXPECT_EQ(judge({mean, 1.0 / std::sqrt(w1 + w2), 4.0}, band_pm(1.0, 0.1)).outcome,
            Outcome::kReproduced);
}

TEST(Combine, APartWithoutAnErrorIsLeftOutAndCounted) {
  const Combined c = combine({{1.0, 0.1, INFINITY}, {2.0, NAN, INFINITY}, {NAN, 0.1, INFINITY}});
  EXPECT_EQ(c.used, 1u);
  EXPECT_EQ(c.left_out, 2u);
  EXPECT_EQ(c.estimate.value, 1.0);
  EXPECT_TRUE(std::isnan(combine({}).estimate.value));
  // An exact part (error 0) keeps a finite weight: the mean is its value.
  const Combined exact = combine({{1.0, 0.0, INFINITY}, {1.5, 0.1, INFINITY}});
  EXPECT_NEAR(exact.estimate.value, 1.0, 1e-9);
  EXPECT_TRUE(std::isfinite(exact.estimate.error));
}

}  // namespace
}  // namespace fj::report
