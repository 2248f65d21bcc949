// The scaling fit G/G_lin = F(gamma0 / (mu^b1 (phi - phi_c)^b2)) (SPEC §4, supplement S16).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "Noise.h"
#include "analysis/ScalingFit.h"

namespace fj::analysis {
namespace {

constexpr ScalingParams kTruth{1.0, 0.9, -1.13, 1.13};

// The paper's grid (SPEC §5, Fig 4): mu in {1e-2, 1e-3, 1e-4}, phi - phi_c in {1e-4, 2e-4,
// 5e-4, 1e-3, 1e-2}, gamma0 = 1, 2, 5 per decade from 1e-8 to 1e-2 (19 amplitudes): 285 points.
// G_lin depends on (mu, dphi) like the paper's G0 + A dphi^0.5; G = G_lin F (1 + noise e).
std::vector<ScalingPoint> paper_grid(double noise_sd, std::uint64_t seed) {
  testing::Noise noise(seed);
  std::vector<ScalingPoint> points;
  for (double mu : {1e-2, 1e-3, 1e-4}) {
    for (double dphi : {1e-4, 2e-4, 5e-4, 1e-3, 1e-2}) {
      const double g_lin = 0.05 + 0.4 * std::sqrt(dphi);
      for (double decade = 1e-8; decade < 2e-2; decade *= 10) {
        for (double m : {1.0, 2.0, 5.0}) {
          const double gamma0 = m * decade;
          if (gamma0 > 1.0001e-2) continue;
          ScalingPoint p;
          p.mu = mu;
          p.dphi = dphi;
          p.gamma0 = gamma0;
          p.g_lin = g_lin;
          const double f = scaling_function(scaling_variable(p, kTruth), kTruth.a0, kTruth.a1);
          p.g = g_lin * f * (1.0 + noise_sd * noise.normal());
          points.push_back(p);
        }
      }
    }
  }
  return points;
}

double param(const ScalingParams& p, int k) {
  const double v[4] = {p.b1, p.b2, p.a0, p.a1};
  return v[k];
}
const char* kNames[4] = {"b1", "b2", "A0", "A1"};

TEST(ScalingFit, NoiseFreeDataGiveTheParametersBack) {
  const auto points = paper_grid(0.0, 0);
  ASSERT_EQ(points.size(), 285u);
  for (ScalingResidual residual : {ScalingResidual::kLog, ScalingResidual::kAbsolute}) {
    ScalingFitOptions options;
    options.residual = residual;
    const ScalingFitResult r = fit_scaling(points, options);
    ASSERT_TRUE(r.converged) << r.message;
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(param(r.params, k), param(kTruth, k), 1e-7) << kNames[k];
    }
    EXPECT_LT(r.chi2, 1e-20);
    EXPECT_EQ(r.used.size(), 285u);
    EXPECT_TRUE(r.excluded.empty());
  }
}

// One seeded data set. A correct fit leaves some parameter beyond 2 SE for a fraction of seeds:
// measured over 400 seeds, 13.8% (each parameter's |z| has rms 1.00 +- 0.03, mean within 0.09).
// The first seed tried, 20170601, is one of them (A1 at z = -2.5); this is the next one. The
// seed-independent check is StandardErrorsHaveTheirNominalCoverage below.
TEST(ScalingFit, TwoPercentNoiseWithinTwoStandardErrors) {
  const auto points = paper_grid(0.02, 20170602);
  const ScalingFitResult r = fit_scaling(points);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.dof, 281u);
  for (int k = 0; k < 4; ++k) {
    const double se = param(r.std_errors, k);
    EXPECT_GT(se, 0.0) << kNames[k];
    EXPECT_LT(se, 0.05) << kNames[k];  // the data do determine each parameter
    EXPECT_LT(std::abs(param(r.params, k) - param(kTruth, k)), 2.0 * se)
        << kNames[k] << " = " << param(r.params, k) << " +- " << se;
  }
  // chi^2/dof estimates the variance of ln(1 + 0.02 xi), about 0.02^2.
  EXPECT_NEAR(std::sqrt(r.reduced_chi2), 0.02, 0.003);
}

// The reported standard errors are right, not just large: over 100 seeds, each parameter is
// within 1 SE in ~68% and within 2 SE in ~95% of the fits (400 trials; binomial sd 2.3% and 1.1%,
// bounds at about 4 sd).
TEST(ScalingFit, StandardErrorsHaveTheirNominalCoverage) {
  int within1 = 0, within2 = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const ScalingFitResult r = fit_scaling(paper_grid(0.02, 1000 + seed));
    ASSERT_TRUE(r.converged) << r.message;
    for (int k = 0; k < 4; ++k) {
      const double z = std::abs(param(r.params, k) - param(kTruth, k)) / param(r.std_errors, k);
      within1 += z < 1.0;
      within2 += z < 2.0;
      ++trials;
    }
  }
  EXPECT_GT(within1, 0.59 * trials);
  EXPECT_LT(within1, 0.77 * trials);
  EXPECT_GT(within2, 0.91 * trials);
}

// Second plateau: at mu = 1e-4 and 1e-3 the data flatten at the frictionless G_fl = 0.6 G_lin
// once G_lin F has fallen below it. The rule (plateau_rtol = 0.1 here: 5 sd of the 2% noise, so
// no injected point escapes by chance) must remove every injected point, and only points at the
// crossover besides; then the fit is unbiased, while without the rule it is not.
TEST(ScalingFit, SecondPlateauPointsAreExcluded) {
  auto points = paper_grid(0.02, 4242);
  testing::Noise noise(99);
  std::set<std::size_t> injected;
  std::vector<double> clean(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    ScalingPoint& p = points[i];
    clean[i] = p.g_lin * scaling_function(scaling_variable(p, kTruth), kTruth.a0, kTruth.a1);
    if (p.mu > 2e-3) continue;
    p.g_frictionless = 0.6 * p.g_lin;
    if (clean[i] < p.g_frictionless) {
      p.g = p.g_frictionless * (1.0 + 0.02 * noise.normal());
      injected.insert(i);
    }
  }
  ASSERT_GT(injected.size(), 40u);

  ScalingFitOptions options;
  options.second_plateau.plateau_rtol = 0.1;
  const ScalingFitResult r = fit_scaling(points, options);
  ASSERT_TRUE(r.converged) << r.message;
  std::set<std::size_t> excluded;
  for (const ExcludedPoint& e : r.excluded) {
    excluded.insert(e.index);
    EXPECT_NE(e.reason.find("second plateau"), std::string::npos) << e.reason;
  }
  for (std::size_t i : injected) EXPECT_TRUE(excluded.count(i)) << "injected point " << i;
  std::size_t extra = 0;
  for (std::size_t i : excluded) {
    if (injected.count(i)) continue;
    ++extra;
    // An excluded point on the F branch must be at the crossover: G_lin F near G_fl.
    EXPECT_LT(std::abs(clean[i] / points[i].g_frictionless - 1.0), 0.2) << "point " << i;
  }
  EXPECT_LT(extra, injected.size() / 4);
  EXPECT_EQ(r.used.size() + r.excluded.size(), points.size());
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT(std::abs(param(r.params, k) - param(kTruth, k)), 2.0 * param(r.std_errors, k))
        << kNames[k];
  }

  // Without the rule the plateau points pull the fit off by many standard errors.
  ScalingFitOptions none;
  none.second_plateau.plateau_rtol = -1.0;  // no point is within a negative tolerance
  const ScalingFitResult biased = fit_scaling(points, none);
  ASSERT_TRUE(biased.converged) << biased.message;
  EXPECT_TRUE(biased.excluded.empty());
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    worst = std::max(
        worst, std::abs(param(biased.params, k) - param(kTruth, k)) / param(biased.std_errors, k));
  }
  EXPECT_GT(worst, 5.0);
}

// A frictionless value not distinctly below G_lin does not mark a plateau (rule (b)).
TEST(ScalingFit, PlateauRuleNeedsDistinctPlateaus) {
  ScalingPoint p;
  p.mu = 1e-3;
  p.dphi = 1e-3;
  p.gamma0 = 1e-7;
  p.g_lin = 1.0;
  p.g = 0.98;
  p.g_frictionless = 0.97;  // > 0.9 G_lin
  EXPECT_EQ(second_plateau_reason(p, {}), "");
  p.g_frictionless = 0.5;
  p.g = 0.52;
  EXPECT_NE(second_plateau_reason(p, {}), "");
  p.g = 0.6;  // 20% above G_fl: still on the F branch
  EXPECT_EQ(second_plateau_reason(p, {}), "");
}

TEST(ScalingFit, UserPredicateExcludesAndIsReported) {
  const auto points = paper_grid(0.0, 0);
  ScalingFitOptions options;
  options.second_plateau.exclude = [](const ScalingPoint& p) { return p.gamma0 > 1.5e-3; };
  const ScalingFitResult r = fit_scaling(points, options);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.excluded.size(), 45u);  // gamma0 = 2e-3, 5e-3, 1e-2 at 15 (mu, dphi)
  for (const ExcludedPoint& e : r.excluded) {
    EXPECT_GT(points[e.index].gamma0, 1.5e-3);
    EXPECT_EQ(e.reason, "excluded by the user rule");
  }
  EXPECT_NEAR(r.params.b2, 0.9, 1e-7);
}

TEST(ScalingFit, RejectsBadPointsNamingThem) {
  auto points = paper_grid(0.0, 0);
  points[17].g = -0.1;
  try {
    (void)fit_scaling(points);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("point 17"), std::string::npos) << e.what();
  }
  points[17].g = 0.1;
  points[3].error = 0.01;  // errors for one point only
  EXPECT_THROW((void)fit_scaling(points), std::invalid_argument);
  points[3].error = 0.0;
  points[5].dphi = 0.0;
  EXPECT_THROW((void)fit_scaling(points), std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis

namespace fj::analysis {
namespace {

// F(x) = 1 / (1 + exp(A0 + A1 ln x)) = 1 / (1 + e^A0 x^A1) (SPEC §4), written out by hand; and
// x = gamma0 / (mu^b1 dphi^b2).
TEST(ScalingFunction, IsTheHandWrittenFormula) {
  for (double a0 : {-1.13, 0.0, 0.7})
    for (double a1 : {0.75, 1.13, 2.0})
      for (double x : {1e-3, 0.1, 1.0, 7.5, 300.0}) {
        const double by_hand = 1.0 / (1.0 + std::exp(a0) * std::pow(x, a1));
        EXPECT_NEAR(scaling_function(x, a0, a1), by_hand, 1e-14 * by_hand)
            << "x = " << x << ", A0 = " << a0 << ", A1 = " << a1;
      }
  EXPECT_NEAR(scaling_function(1.0, 0.0, 1.13), 0.5, 1e-15) << "F(1) = 1/2 at A0 = 0";
  ScalingPoint p;
  p.mu = 0.01;
  p.dphi = 2e-3;
  p.gamma0 = 1e-5;
  const ScalingParams q{1.0, 0.9, 0.0, 1.0};
  EXPECT_NEAR(scaling_variable(p, q), 1e-5 / (std::pow(0.01, 1.0) * std::pow(2e-3, 0.9)), 1e-12);
}

// phi_c's error by the fit moved both ways, against the two moved fits made here by hand: half
// their difference joins each standard error in quadrature; with one side past phi_c (an error
// as large as the smallest dphi), the other side's whole change.
TEST(ScalingFitWithPhiC, HalfTheChangeOfTheTwoMovedFitsJoinsEachError) {
  const auto points = paper_grid(0.01, 7);
  const ScalingFitResult plain = fit_scaling(points);
  ASSERT_TRUE(plain.converged);
  const std::vector<double> none(points.size(), 0.0);
  const ScalingFitWithPhiC same = fit_scaling_with_phi_c(points, none);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(param(same.phi_c_errors, k), 0.0) << kNames[k];
    EXPECT_EQ(param(same.fit.std_errors, k), param(plain.std_errors, k)) << kNames[k];
  }
  const auto moved_by = [&](double shift) {
    auto p = points;
    for (auto& q : p) q.dphi += shift;
    return fit_scaling(p);
  };
  const std::vector<double> small(points.size(), 2e-5);
  const ScalingFitWithPhiC both = fit_scaling_with_phi_c(points, small);
  const ScalingFitResult lo = moved_by(-2e-5), hi = moved_by(2e-5);
  ASSERT_TRUE(lo.converged && hi.converged);
  for (int k = 0; k < 4; ++k) {
    const double part = 0.5 * std::abs(param(hi.params, k) - param(lo.params, k));
    EXPECT_DOUBLE_EQ(param(both.phi_c_errors, k), part) << kNames[k];
    EXPECT_DOUBLE_EQ(param(both.fit.std_errors, k), std::hypot(param(plain.std_errors, k), part))
        << kNames[k];
  }
  EXPECT_GT(both.phi_c_errors.b2, 0.0);  // b2 is the exponent of dphi: it must move
  const std::vector<double> large(points.size(), 1e-4);  // the smallest dphi: -1e-4 takes it to 0
  const ScalingFitWithPhiC one = fit_scaling_with_phi_c(points, large);
  const ScalingFitResult up = moved_by(1e-4);
  ASSERT_TRUE(up.converged);
  for (int k = 0; k < 4; ++k)
    EXPECT_DOUBLE_EQ(param(one.phi_c_errors, k), std::abs(param(up.params, k) - param(plain.params, k)))
        << kNames[k];
  EXPECT_THROW((void)fit_scaling_with_phi_c(points, std::vector<double>(3, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
