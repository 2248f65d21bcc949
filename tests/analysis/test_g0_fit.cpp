// G_lin = G0 + A (phi - phi_c)^a per mu (SPEC §4, paper Eq. 8).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/G0Fit.h"

namespace fj::analysis {
namespace {

const std::vector<double> kPaperDphi = {1e-4, 2e-4, 5e-4, 1e-3, 1e-2};

std::vector<double> model(const std::vector<double>& dphi, double g0, double amp, double a) {
  std::vector<double> g;
  for (double x : dphi) g.push_back(g0 + amp * std::pow(x, a));
  return g;
}

TEST(G0Fit, RecoversExactParametersOnThePaperGrid) {
  struct Case {
    double g0, amp, a;
  };
  for (const Case c : {Case{0.12, 1.5, 0.52}, Case{0.02, 0.8, 0.5}, Case{0.3, 4.0, 1.0}}) {
    const auto g = model(kPaperDphi, c.g0, c.amp, c.a);
    const G0FitResult r = fit_g0(kPaperDphi, g);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.g0, c.g0, 1e-8);
    EXPECT_NEAR(r.amplitude, c.amp, 1e-7 * c.amp);
    EXPECT_NEAR(r.exponent, c.a, 1e-8);
    EXPECT_EQ(r.dof, 2u);
    EXPECT_LT(r.chi2, 1e-20);  // residuals ~1e-10 G: the solver's xtol, not rounding
  }
}

// 0.2% noise with known errors (unscaled covariance): each parameter within 2 SE; and over 200
// seeds the 2-SE coverage is near its nominal 95% (600 trials, binomial sd 0.9%).
TEST(G0Fit, NoisyDataWithKnownErrors) {
  const double g0 = 0.12, amp = 1.5, a = 0.52;
  const auto clean = model(kPaperDphi, g0, amp, a);
  std::vector<double> errors;
  for (double v : clean) errors.push_back(0.002 * v);
  int within2 = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    testing::Noise noise(seed);
    std::vector<double> g = clean;
    for (std::size_t i = 0; i < g.size(); ++i) g[i] += errors[i] * noise.normal();
    const G0FitResult r = fit_g0(kPaperDphi, g, errors);
    ASSERT_TRUE(r.converged) << r.message;
    const double z[3] = {(r.g0 - g0) / r.g0_error, (r.amplitude - amp) / r.amplitude_error,
                         (r.exponent - a) / r.exponent_error};
    if (seed == 1) {
      for (double v : z) EXPECT_LT(std::abs(v), 2.0);
      EXPECT_GT(r.exponent_error, 0.0);
      EXPECT_LT(r.exponent_error, 0.05);
    }
    for (double v : z) {
      within2 += std::abs(v) < 2.0;
      ++trials;
    }
  }
  EXPECT_GT(within2, 0.91 * trials);
  EXPECT_LT(within2, 0.99 * trials);
}

// Without errors the covariance is scaled by chi^2/dof; on a denser grid (12 points) a small
// noise still gives the parameters back within 2 SE.
TEST(G0Fit, NoisyDataWithoutErrors) {
  std::vector<double> dphi;
  for (double x = 1e-4; x < 1.1e-2; x *= 1.55) dphi.push_back(x);
  ASSERT_GE(dphi.size(), 10u);
  auto g = model(dphi, 0.08, 1.1, 0.48);
  testing::Noise noise(31337);
  for (double& v : g) v *= 1.0 + 0.003 * noise.normal();
  const G0FitResult r = fit_g0(dphi, g);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(std::abs(r.g0 - 0.08), 2.0 * r.g0_error);
  EXPECT_LT(std::abs(r.amplitude - 1.1), 2.0 * r.amplitude_error);
  EXPECT_LT(std::abs(r.exponent - 0.48), 2.0 * r.exponent_error);
  EXPECT_GT(r.g0_error, 0.0);
}

TEST(G0Fit, RejectsBadInput) {
  const auto g = model(kPaperDphi, 0.1, 1.0, 0.5);
  std::vector<double> bad = kPaperDphi;
  bad[2] = -1e-3;
  try {
    (void)fit_g0(bad, g);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 2"), std::string::npos) << e.what();
  }
  const std::vector<double> three(kPaperDphi.begin(), kPaperDphi.begin() + 3);
  const std::vector<double> g3(g.begin(), g.begin() + 3);
  EXPECT_THROW((void)fit_g0(three, g3), std::invalid_argument);
  const std::vector<double> zero_error = {1, 1, 0, 1, 1};
  EXPECT_THROW((void)fit_g0(kPaperDphi, g, zero_error), std::invalid_argument);
}

TEST(G0Fit, PhiCErrorIsPropagatedAsHalfTheChangeOverPlusMinusOneError) {
  // Exact data of G0 = 0.1, A = 1, a = 0.5 on the paper's dphi. Without a phi_c error the phi_c
  // parts are 0; with sigma = 2e-5 each is half the change of the fit over dphi -/+ sigma,
  // computed here by fitting the moved data directly (and clearly not 0: the 1e-4 point moves
  // by 20%).
  const auto g = model(kPaperDphi, 0.1, 1.0, 0.5);
  const std::vector<double> none(kPaperDphi.size(), 0.0), sigma(kPaperDphi.size(), 2e-5);
  const G0FitWithPhiC exact = fit_g0_with_phi_c(kPaperDphi, g, {}, none);
  ASSERT_TRUE(exact.fit.converged) << exact.fit.message;
  EXPECT_EQ(exact.g0_phi_c, 0.0);
  EXPECT_EQ(exact.exponent_phi_c, 0.0);
  const G0FitWithPhiC with = fit_g0_with_phi_c(kPaperDphi, g, {}, sigma);
  ASSERT_TRUE(with.fit.converged);
  EXPECT_NEAR(with.fit.g0, exact.fit.g0, 1e-12) << "the central fit is the plain one";
  std::vector<double> lo = kPaperDphi, hi = kPaperDphi;
  for (std::size_t k = 0; k < lo.size(); ++k) lo[k] -= 2e-5, hi[k] += 2e-5;
  const G0FitResult down = fit_g0(lo, g), up = fit_g0(hi, g);
  ASSERT_TRUE(down.converged && up.converged);
  EXPECT_NEAR(with.g0_phi_c, 0.5 * std::abs(up.g0 - down.g0), 1e-12);
  EXPECT_NEAR(with.exponent_phi_c, 0.5 * std::abs(up.exponent - down.exponent), 1e-12);
  EXPECT_NEAR(with.amplitude_phi_c, 0.5 * std::abs(up.amplitude - down.amplitude), 1e-12);
  EXPECT_GT(with.g0_phi_c, 1e-3);
  // An error larger than the smallest dphi: only the + side stays above phi_c, its whole change.
  const std::vector<double> big(kPaperDphi.size(), 2e-4);
  std::vector<double> far = kPaperDphi;
  for (double& d : far) d += 2e-4;
  const G0FitWithPhiC one_side = fit_g0_with_phi_c(kPaperDphi, g, {}, big);
  EXPECT_NEAR(one_side.g0_phi_c, std::abs(fit_g0(far, g).g0 - exact.fit.g0), 1e-12);
}

}  // namespace
}  // namespace fj::analysis
