// G_lin = lim_{gamma0 -> 0} G from the amplitudes gamma0 >= 1e-7 (SPEC §4).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/LinearExtrapolation.h"
#include "analysis/ScalingFit.h"

namespace fj::analysis {
namespace {

// A log grid 1, 2, 5 per decade from 1e-8 to 1e-2.
std::vector<double> amplitude_grid() {
  std::vector<double> g;
  for (double decade = 1e-8; decade < 1.5e-2; decade *= 10) {
    for (double m : {1.0, 2.0, 5.0}) {
      if (m * decade <= 1.0001e-2) g.push_back(m * decade);
    }
  }
  return g;
}

TEST(LinearExtrapolation, ExactLineIsExtrapolatedExactly) {
  // G = G_lin (1 - gamma0 / gamma_c) on the amplitudes >= 1e-7, given out of order, with the
  // amplitudes below 1e-7 spoiled to show they are not used.
  const double g_lin = 0.42, gamma_c = 3e-6;
  std::vector<double> gamma0 = {5e-7, 1e-8, 1e-7, 2e-8, 2e-7, 5e-8, 1e-6};
  std::vector<double> g;
  for (double x : gamma0) g.push_back(x < 1e-7 ? 100.0 : g_lin * (1.0 - x / gamma_c));
  const LinearLimit r = extrapolate_to_zero_amplitude(gamma0, g);
  EXPECT_EQ(r.method, LinearLimitMethod::kLinearFit);
  EXPECT_NEAR(r.g_lin, g_lin, 1e-12);
  EXPECT_NEAR(r.slope, -g_lin / gamma_c, 1e-9 * g_lin / gamma_c);
  EXPECT_LT(r.uncertainty, 1e-12);
  ASSERT_EQ(r.used.size(), 3u);
  EXPECT_EQ(r.used[0], 2u);  // 1e-7
  EXPECT_EQ(r.used[1], 4u);  // 2e-7
  EXPECT_EQ(r.used[2], 0u);  // 5e-7
  EXPECT_NEAR(r.relative_drop, 1e-7 / gamma_c, 1e-9);
}

// The paper's scaling function: 1 - F ~ e^A0 x^1.13 is not quite linear in gamma0, so the line
// over 1e-7, 2e-7, 5e-7 leaves a bias of about a third of the deviation at the smallest
// amplitude (here 8e-4 relative there, 3e-4 for the line), on the other side.
TEST(LinearExtrapolation, RecoversThePlateauOfTheScalingFunction) {
  const double g_lin = 0.3;
  const double gamma_c = 1e-2 * std::pow(1e-3, 0.9);  // mu = 1e-2, phi - phi_c = 1e-3
  std::vector<double> gamma0 = amplitude_grid(), g;
  for (double x : gamma0) g.push_back(g_lin * scaling_function(x / gamma_c, -1.13, 1.13));
  const LinearLimit r = extrapolate_to_zero_amplitude(gamma0, g);
  EXPECT_EQ(r.method, LinearLimitMethod::kLinearFit);
  ASSERT_DOUBLE_EQ(gamma0[3], 1e-7);
  ASSERT_EQ(r.used.front(), 3u);
  const double error = std::abs(r.g_lin - g_lin);
  EXPECT_LT(error, 5e-4 * g_lin);
  EXPECT_LT(error, 0.5 * std::abs(g[3] - g_lin));
  EXPECT_GT(r.g_lin, g_lin);
  EXPECT_GT(r.relative_drop, 0.0);
}

// Flat data with 1% noise: when the slope is not significant, G_lin is the mean of the three
// smallest amplitudes and its uncertainty the standard error of that mean (sample sd / sqrt 3);
// the truth is within 3.5 true standard errors (0.01 G / sqrt 3) of it in every trial.
TEST(LinearExtrapolation, NoisyPlateauGivesTheMean) {
  const double g_lin = 0.25;
  const double true_se = 0.01 * g_lin / std::sqrt(3.0);
  std::vector<double> gamma0 = {1e-7, 2e-7, 5e-7, 1e-6};
  testing::Noise noise(7);
  std::size_t plateaus = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> g;
    for (std::size_t i = 0; i < gamma0.size(); ++i)
      g.push_back(g_lin * (1.0 + 0.01 * noise.normal()));
    const LinearLimit r = extrapolate_to_zero_amplitude(gamma0, g);
    if (r.method != LinearLimitMethod::kPlateauMean) continue;
    ++plateaus;
    const double mean = (g[0] + g[1] + g[2]) / 3.0;
    double ss = 0.0;
    for (int i = 0; i < 3; ++i) ss += (g[i] - mean) * (g[i] - mean);
    EXPECT_NEAR(r.g_lin, mean, 1e-15);
    EXPECT_NEAR(r.uncertainty, std::sqrt(ss / 2.0 / 3.0), 1e-15);
    EXPECT_EQ(r.slope, 0.0);
    EXPECT_LT(std::abs(r.g_lin - g_lin), 3.5 * true_se) << "trial " << trial;
  }
  // |t| > 2 for the slope of pure noise with 1 dof happens in ~30% of the trials.
  EXPECT_GE(plateaus, 25u);
  EXPECT_LT(plateaus, 50u);
}

TEST(LinearExtrapolation, ExactPlateauHasNoUncertainty) {
  std::vector<double> gamma0 = {1e-7, 2e-7, 5e-7}, g = {0.2, 0.2, 0.2};
  const LinearLimit r = extrapolate_to_zero_amplitude(gamma0, g);
  EXPECT_EQ(r.method, LinearLimitMethod::kPlateauMean);
  EXPECT_DOUBLE_EQ(r.g_lin, 0.2);
  EXPECT_LT(r.uncertainty, 1e-16);  // rounding of the mean only
}

TEST(LinearExtrapolation, RejectsTooFewAmplitudesAndBadValues) {
  std::vector<double> gamma0 = {1e-8, 5e-8, 1e-7, 2e-7}, g = {1, 1, 1, 1};
  try {
    (void)extrapolate_to_zero_amplitude(gamma0, g);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 amplitudes >= gamma0_min"), std::string::npos)
        << e.what();
  }
  std::vector<double> neg = {1e-7, -2e-7, 5e-7};
  EXPECT_THROW((void)extrapolate_to_zero_amplitude(neg, std::vector<double>{1, 1, 1}),
               std::invalid_argument);
  std::vector<double> same = {1e-7, 1e-7, 1e-7};
  EXPECT_THROW((void)extrapolate_to_zero_amplitude(same, std::vector<double>{1, 2, 3}),
               std::invalid_argument);
  EXPECT_THROW((void)extrapolate_to_zero_amplitude(gamma0, g, {1e-7, 2, 2.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
