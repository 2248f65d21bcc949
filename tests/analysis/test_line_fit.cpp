// The one line fit (GSL): unweighted and weighted, with an intercept and through the origin
// (G0 against Z0 - Z_iso, supplement S18), against hand-computed values; the error scaling rule;
// and the coverage factor of a "2 sigma" interval.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/LineFit.h"

namespace fj::analysis {
namespace {

TEST(LineThroughOrigin, ExactProportionality) {
  const std::vector<double> x = {0.1, 0.3, 0.45, 0.7, 0.9};
  std::vector<double> y;
  for (double v : x) y.push_back(0.37 * v);
  const LineFit r = fit_line_through_origin(x, y);
  EXPECT_NEAR(r.slope, 0.37, 1e-15);
  EXPECT_NEAR(r.slope_error, 0.0, 1e-15);
  EXPECT_NEAR(r.r_squared, 1.0, 1e-15);
  EXPECT_NEAR(r.r_squared_centered, 1.0, 1e-15);
  EXPECT_EQ(r.n, 5u);
}

// Hand-computed: x = (1, 2, 3), y = (1, 3, 2): s = 13/14, RSS = 14 - 169/14 = 27/14,
// SE = sqrt(27/14 / 2 / 14), R^2 = 1 - (27/14)/14, R^2_centred = 1 - (27/14)/2.
TEST(LineThroughOrigin, HandComputedValues) {
  const LineFit r =
      fit_line_through_origin(std::vector<double>{1, 2, 3}, std::vector<double>{1, 3, 2});
  EXPECT_NEAR(r.slope, 13.0 / 14.0, 1e-15);
  EXPECT_NEAR(r.chi2, 27.0 / 14.0, 1e-14);
  EXPECT_NEAR(r.slope_error, std::sqrt(27.0 / 14.0 / 2.0 / 14.0), 1e-15);
  EXPECT_NEAR(r.r_squared, 1.0 - 27.0 / 14.0 / 14.0, 1e-15);
  EXPECT_NEAR(r.r_squared_centered, 1.0 - 27.0 / 14.0 / 2.0, 1e-14);
  EXPECT_EQ(r.dof, 2u);
}

// Data far from the origin that are flat: the uncentred R^2 is high, the centred one is not.
TEST(LineThroughOrigin, CentredRSquaredFlagsAConstant) {
  const std::vector<double> x = {1.0, 1.1, 1.2, 1.3}, y = {2.0, 2.0, 2.0, 2.01};
  const LineFit r = fit_line_through_origin(x, y);
  EXPECT_GT(r.r_squared, 0.99);
  EXPECT_LT(r.r_squared_centered, 0.0);
}

// Weighted through the origin, errors (1, 2): s = sum w x y / sum w x^2 = (1*1*1 + 1/4*2*3) /
// (1 + 1/4*4) = 2.5/2 = 1.25, var = 1/sum w x^2 = 1/2, chi2 = (1-1.25)^2 + (3-2.5)^2/4 = 0.125
// (< dof = 1: not scaled).
TEST(LineThroughOrigin, WeightedHandComputed) {
  const LineFit r = fit_line_through_origin(std::vector<double>{1, 2}, std::vector<double>{1, 3},
                                            std::vector<double>{1, 2});
  EXPECT_TRUE(r.weighted);
  EXPECT_NEAR(r.slope, 1.25, 1e-15);
  EXPECT_NEAR(r.chi2, 0.125, 1e-15);
  EXPECT_NEAR(r.slope_error, std::sqrt(0.5), 1e-15);
}

// A known slope with noise: within 2 of its standard errors.
TEST(LineThroughOrigin, NoisySlope) {
  testing::Noise noise(5);
  std::vector<double> x, y;
  for (int i = 1; i <= 8; ++i) {
    x.push_back(0.1 * i);
    y.push_back(0.25 * x.back() + 0.002 * noise.normal());
  }
  const LineFit r = fit_line_through_origin(x, y);
  EXPECT_GT(r.slope_error, 0.0);
  EXPECT_LT(std::abs(r.slope - 0.25), 2.0 * r.slope_error);
  EXPECT_GT(r.r_squared_centered, 0.99);
}

TEST(LineThroughOrigin, RejectsBadInput) {
  EXPECT_THROW(fit_line_through_origin(std::vector<double>{1.0}, std::vector<double>{1.0}),
               std::invalid_argument);
  EXPECT_THROW(fit_line_through_origin(std::vector<double>{0, 0}, std::vector<double>{1, 2}),
               std::invalid_argument);
  EXPECT_THROW(fit_line_through_origin(std::vector<double>{1, 2}, std::vector<double>{1}),
               std::invalid_argument);
  EXPECT_THROW(fit_line_through_origin(std::vector<double>{1, 2}, std::vector<double>{1, 2},
                                       std::vector<double>{1, 0}),
               std::invalid_argument);
}

// With an intercept, x = (0, 1, 2), y = (1, 2, 4): slope 3/2, intercept 5/6, RSS = 1/6,
// s^2 = RSS / 1, SE(slope) = sqrt(s^2 / sum (x - 1)^2) = sqrt(1/12),
// SE(intercept) = sqrt(s^2 (1/3 + 1/2)) = sqrt(5/36).
TEST(LineFit, HandComputedValues) {
  const LineFit r = fit_line(std::vector<double>{0, 1, 2}, std::vector<double>{1, 2, 4});
  EXPECT_FALSE(r.weighted);
  EXPECT_NEAR(r.slope, 1.5, 1e-15);
  EXPECT_NEAR(r.intercept, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(r.chi2, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(r.slope_error, std::sqrt(1.0 / 12.0), 1e-15);
  EXPECT_NEAR(r.intercept_error, std::sqrt(5.0 / 36.0), 1e-15);
  EXPECT_EQ(r.dof, 1u);
}

// Weighted: points that scatter more than their errors get their errors scaled by
// sqrt(chi2 / dof); points that scatter less keep the errors' own.
TEST(LineFit, WeightedErrorsAreAtLeastWhatTheScatterSays) {
  const std::vector<double> x = {0, 1, 2, 3}, y = {0.0, 1.3, 1.7, 3.2};
  const std::vector<double> small = {0.01, 0.01, 0.01, 0.01}, large = {10, 10, 10, 10};
  const LineFit a = fit_line(x, y, small), b = fit_line(x, y, large), u = fit_line(x, y);
  EXPECT_NEAR(a.slope, u.slope, 1e-12) << "equal weights: the unweighted slope";
  EXPECT_GT(a.chi2 / a.dof, 1.0);
  EXPECT_NEAR(a.slope_error, u.slope_error, 1e-12) << "scaled to the scatter";
  EXPECT_NEAR(b.slope_error, 10.0 / std::sqrt(5.0), 1e-12) << "the errors' own: 10 / sqrt(sum (x - 1.5)^2)";
}

TEST(LineFit, RejectsBadInput) {
  EXPECT_THROW(fit_line(std::vector<double>{1, 1}, std::vector<double>{1, 2}),
               std::invalid_argument);
  EXPECT_THROW(fit_line(std::vector<double>{1}, std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(fit_line(std::vector<double>{1, NAN}, std::vector<double>{1, 2}),
               std::invalid_argument);
}

// Student-t quantiles of the 95.45% two-sided interval (tables): dof 1: 13.97, 2: 4.527,
// 5: 2.649, 30: 2.087; infinite: 2.
TEST(CoverageFactor, IsStudentTAtTwoSigmaCoverage) {
  EXPECT_NEAR(coverage_factor(1), 13.97, 0.01);
  EXPECT_NEAR(coverage_factor(2), 4.527, 0.001);
  EXPECT_NEAR(coverage_factor(5), 2.649, 0.001);
  EXPECT_NEAR(coverage_factor(30), 2.087, 0.001);
  EXPECT_EQ(coverage_factor(INFINITY), 2.0);
  EXPECT_TRUE(std::isnan(coverage_factor(0)));
}

}  // namespace
}  // namespace fj::analysis
