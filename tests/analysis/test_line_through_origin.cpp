// G0 against Z0 - Z_iso: a line through the origin (SPEC §4, supplement S18).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/LineThroughOrigin.h"

namespace fj::analysis {
namespace {

TEST(LineThroughOrigin, ExactProportionality) {
  const std::vector<double> x = {0.1, 0.3, 0.45, 0.7, 0.9};
  std::vector<double> y;
  for (double v : x) y.push_back(0.37 * v);
  const OriginLineFit r = fit_line_through_origin(x, y);
  EXPECT_NEAR(r.slope, 0.37, 1e-15);
  EXPECT_NEAR(r.slope_error, 0.0, 1e-15);
  EXPECT_NEAR(r.r_squared, 1.0, 1e-15);
  EXPECT_NEAR(r.r_squared_centered, 1.0, 1e-15);
  EXPECT_EQ(r.n, 5u);
}

// Hand-computed: x = (1, 2, 3), y = (1, 3, 2): s = 13/14, RSS = 14 - 169/14 = 27/14,
// SE = sqrt(27/14 / 2 / 14), R^2 = 1 - (27/14)/14, R^2_centred = 1 - (27/14)/2.
TEST(LineThroughOrigin, HandComputedValues) {
  const OriginLineFit r =
      fit_line_through_origin(std::vector<double>{1, 2, 3}, std::vector<double>{1, 3, 2});
  EXPECT_NEAR(r.slope, 13.0 / 14.0, 1e-15);
  EXPECT_NEAR(r.rss, 27.0 / 14.0, 1e-14);
  EXPECT_NEAR(r.slope_error, std::sqrt(27.0 / 14.0 / 2.0 / 14.0), 1e-15);
  EXPECT_NEAR(r.r_squared, 1.0 - 27.0 / 14.0 / 14.0, 1e-15);
  EXPECT_NEAR(r.r_squared_centered, 1.0 - 27.0 / 14.0 / 2.0, 1e-14);
}

// Data far from the origin that are flat: the uncentred R^2 is high, the centred one is not.
TEST(LineThroughOrigin, CentredRSquaredFlagsAConstant) {
  const std::vector<double> x = {1.0, 1.1, 1.2, 1.3}, y = {2.0, 2.0, 2.0, 2.01};
  const OriginLineFit r = fit_line_through_origin(x, y);
  EXPECT_GT(r.r_squared, 0.99);
  EXPECT_LT(r.r_squared_centered, 0.0);
}

// A known slope with noise: within 2 of its standard errors.
TEST(LineThroughOrigin, NoisySlope) {
  testing::Noise noise(5);
  std::vector<double> x, y;
  for (int i = 1; i <= 8; ++i) {
    x.push_back(0.1 * i);
    y.push_back(0.25 * x.back() + 0.002 * noise.normal());
  }
  const OriginLineFit r = fit_line_through_origin(x, y);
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
}

}  // namespace
}  // namespace fj::analysis
