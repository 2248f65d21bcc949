// Every verdict rule of the report on synthetic rows with known answers: one case that must read
// reproduced, one deviates, one not resolved (issue 11); and the thresholds table that
// docs/report.md must print.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "analysis/LineFit.h"
#include "report/Claims.h"
#include "report/Combine.h"
#include "report/Thresholds.h"
#include "report/Verdict.h"

namespace fj::report {
namespace {

std::string key(int k) { return std::string(63, 'a') + static_cast<char>('0' + k % 10); }

std::string sample_name(int k) {
  std::string t = "s";  // appended piecewise: "x" + string trips GCC 12's -Wrestrict
  t += std::to_string(k);
  return t;
}

// A shear of three cycles, a start-up far off and the last two differing by `error` (its
// convergence error).
Shear shear(double mu, double phi, double gamma0, double g, double error,
            const std::string& sample = "s1", double omega = 1e-4, double g_loss = 0.0) {
  static int n = 0;
  return {key(n++), sample, mu, phi, gamma0, omega, g, g_loss, {}, {}, {10.0 * g + 1.0, g + error, g}};
}

const ClaimRow& find(const std::vector<ClaimRow>& rows, const std::string& start) {
  for (const auto& r : rows)
    if (r.quantity.rfind(start, 0) == 0) return r;
  throw std::runtime_error("no row " + start);
}

Outcome outcome(const std::vector<ClaimRow>& rows, const std::string& start) {
  return find(rows, start).verdict.outcome;
}

constexpr Outcome R = Outcome::kReproduced, D = Outcome::kDeviates, N = Outcome::kNotResolved;

// ---- the error of one shear ------------------------------------------------------------------

// Issue 21: the start-up cycle (frictionless G at gamma0 = 1e-7: 41.3, then 0.069) was counted
// against the last, making an error of 41 out of a G of 0.07.
TEST(ShearError, TheStartUpCycleIsNeverCountedAgainstTheLast) {
  Shear s;
  s.cycle_g = {41.3, 0.069};
  s.g = 0.069;
  EXPECT_TRUE(std::isnan(s.g_error())) << "two cycles: the error is not known";
  s.cycle_g = {41.3, 0.0695, 0.069};
  EXPECT_NEAR(s.g_error(), 0.0005, 1e-12);
}

// ---- the value rule --------------------------------------------------------------------------

TEST(ValueRule, InsideOutsideOrOverlappingTheBand) {
  const Band band = band_pm(1.0, 0.1);  // [0.9, 1.1]
  EXPECT_EQ(judge({1.02, 0.02}, band).outcome, R);  // [0.98, 1.06]
  EXPECT_EQ(judge({1.30, 0.05}, band).outcome, D);  // [1.2, 1.4]
  const Verdict open = judge({1.08, 0.02}, band);   // [1.04, 1.12]
  EXPECT_EQ(open.outcome, N);
  EXPECT_NE(open.detail.find("σ <= 0.01 would decide"), std::string::npos) << open.detail;
  EXPECT_EQ(judge({NAN, 0.1}, band).outcome, N);
  EXPECT_EQ(judge({1.0, NAN}, band).outcome, N);
}

TEST(ValueRule, FewDegreesOfFreedomWidenTheInterval) {
  const Band band = band_pm(1.0, 0.1);
  EXPECT_EQ(judge({1.02, 0.03, INFINITY}, band).outcome, R);  // [0.96, 1.08]
  EXPECT_EQ(judge({1.02, 0.03, 2}, band).outcome, N);         // t = 4.53: [0.88, 1.16]
  EXPECT_EQ(judge({1.02, 0.03, 1}, band).outcome, N);
}

TEST(ValueRule, OneSidedBands) {
  EXPECT_EQ(judge({0.3, 0.1}, band_above(0.0)).outcome, R);
  EXPECT_EQ(judge({-0.3, 0.1}, band_above(0.0)).outcome, D);
  EXPECT_EQ(judge({0.04, 0.11}, band_above(0.0)).outcome, N);  // the quick report's G0(0.3)
  EXPECT_EQ(judge({-0.1, 0.02}, band_below(0.0)).outcome, R);
}

TEST(ValueRule, AllOfItsParts) {
  EXPECT_EQ(all_of({reproduced(), reproduced()}, {"a", "b"}).outcome, R);
  EXPECT_EQ(all_of({reproduced(), deviates("x"), not_resolved("y")}, {"a", "b", "c"}).outcome, D);
  const Verdict v = all_of({reproduced(), not_resolved("y")}, {"a", "b"});
  EXPECT_EQ(v.outcome, N);
  EXPECT_NE(v.detail.find("b"), std::string::npos);
}

TEST(ValueRule, FormatsValueAndErrorToTheErrorsDigits) {
  EXPECT_EQ(fmt_pm(1.0012, 0.021), "1.001 ± 0.021");
  EXPECT_EQ(fmt_pm(0.52, NAN), "0.52");
}

// ---- claim 1 -----------------------------------------------------------------------------------

// fig1 at phi = 0.87: mu = 0 and two mu > 0, at gamma0 = 1e-7 and 1e-2.
ReportData claim1(double ratio_small, double error_small, double spread, double ratio_large,
                  double error_large) {
  ReportData d;
  d.linear_regime_phi = 0.87;
  d.linear_regime = {shear(0.0, 0.87, 1e-7, 0.1, 1e-5), shear(0.0, 0.87, 1e-2, 0.05, 1e-5),
            shear(1e-4, 0.87, 1e-7, 0.1 * ratio_small, 0.1 * error_small),
            shear(1e-2, 0.87, 1e-7, 0.1 * ratio_small * (1 + spread), 0.1 * error_small),
            shear(1e-4, 0.87, 1e-2, 0.05 * ratio_large, 0.05 * error_large),
            shear(1e-2, 0.87, 1e-2, 0.05 * ratio_large, 0.05 * error_large)};
  return d;
}

TEST(Claim1, RatioInTheLinearRegimeAboveOne) {
  EXPECT_EQ(outcome(claim1_rows(claim1(7.0, 0.01, 0.0, 1.0, 0.001)), "[1] G(mu>0)/G(mu=0), linear"), R);
  EXPECT_EQ(outcome(claim1_rows(claim1(0.5, 0.001, 0.0, 1.0, 0.001)), "[1] G(mu>0)/G(mu=0), linear"), D);
  EXPECT_EQ(outcome(claim1_rows(claim1(1.05, 0.1, 0.0, 1.0, 0.001)), "[1] G(mu>0)/G(mu=0), linear"), N);
}

TEST(Claim1, SpreadOverMuBelowTenPercent) {
  EXPECT_EQ(outcome(claim1_rows(claim1(7.0, 0.01, 0.02, 1.0, 0.001)), "[1] spread"), R);
  EXPECT_EQ(outcome(claim1_rows(claim1(7.0, 0.01, 0.5, 1.0, 0.001)), "[1] spread"), D);
  EXPECT_EQ(outcome(claim1_rows(claim1(7.0, 0.1, 0.09, 1.0, 0.001)), "[1] spread"), N);
  // The same G at both mu: a spread of 0 whose 2σ interval reaches below 0 is below the band.
  EXPECT_EQ(outcome(claim1_rows(claim1(7.0, 0.01, 0.0, 1.0, 0.001)), "[1] spread"), R);
}

// fig1 at phi = 0.87 over gamma0 = 1e-7, 1e-4, 1e-3, 1e-2: mu = 0 linear, then falling (G 0.1,
// 0.1, 0.08, 0.05, or 0.1 throughout when `frictionless_linear`), and mu = 0.01 at the given
// ratios to it, each with the relative error `error`.
ReportData claim1_amplitudes(const std::vector<double>& ratios, double error,
                             bool frictionless_linear = false) {
  ReportData d;
  d.linear_regime_phi = 0.87;
  const std::vector<double> gamma0{1e-7, 1e-4, 1e-3, 1e-2};
  const std::vector<double> g0{0.1, 0.1, frictionless_linear ? 0.1 : 0.08, frictionless_linear ? 0.1 : 0.05};
  for (std::size_t i = 0; i < gamma0.size(); ++i) {
    d.linear_regime.push_back(shear(0.0, 0.87, gamma0[i], g0[i], 1e-7));
    d.linear_regime.push_back(shear(0.01, 0.87, gamma0[i], g0[i] * ratios[i], g0[i] * ratios[i] * error));
  }
  return d;
}

// Issue 37: the row tested the ratio at our test point 1e-2 against 1 ± 0.1 and read "deviates"
// while the ratio was still falling (6.86 ... 1.88, 1.47). It tests what the paper says now.
TEST(Claim1, AtLargeAmplitudeTheRatioFallsTowardOne) {
  const std::string q = "[1] G(mu>0)/G(mu=0) falls toward 1";
  auto verdict = [&](const ReportData& d) {
    const auto rows = claim1_rows(d);
    return find(rows, q).verdict;
  };
  EXPECT_EQ(verdict(claim1_amplitudes({7, 5, 2, 1.02}, 0.01)).outcome, R);
  const Verdict falling = verdict(claim1_amplitudes({6.9, 5.0, 1.9, 1.47}, 0.01));
  EXPECT_EQ(falling.outcome, N) << falling.text();
  EXPECT_NE(falling.detail.find("still falling at the largest gamma0 0.01"), std::string::npos) << falling.text();
  const Verdict settled = verdict(claim1_amplitudes({7, 3, 1.5, 1.5}, 0.01));
  EXPECT_EQ(settled.outcome, D) << settled.text();
  EXPECT_NE(settled.detail.find("no longer falling"), std::string::npos) << settled.text();
  EXPECT_EQ(verdict(claim1_amplitudes({1.0, 1.5, 2.0, 3.0}, 0.01)).outcome, D);
  // mu = 0 still linear at the largest gamma0: not the nonlinear regime, not tested.
  const Verdict linear = verdict(claim1_amplitudes({7, 5, 2, 1.02}, 0.01, true));
  EXPECT_EQ(linear.outcome, N);
  EXPECT_NE(linear.detail.find("not tested at this preset"), std::string::npos) << linear.text();
  // The row names the frequency the ratios were measured at.
  ReportData d = claim1_amplitudes({7, 5, 2, 1.02}, 0.01);
  d.methods.omega = 2e-3;
  const auto rows = claim1_rows(d);
  EXPECT_NE(find(rows, q).ours.find("mu = 0.01 at omega = 0.002: "), std::string::npos) << find(rows, q).ours;
}

// ---- claim 2 -----------------------------------------------------------------------------------

// fig1: mu = 0 linear (G = 0.1) over six gamma0; mu = 1e-4 starts 7x above and drops to
// `plateau` times G(mu = 0) from the third gamma0 on.
ReportData claim2(double plateau, double error) {
  ReportData d;
  d.linear_regime_phi = 0.87;
  int k = 0;
  for (double g0 : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
    d.linear_regime.push_back(shear(0.0, 0.87, g0, 0.1, 1e-6));
    const double ratio = k < 2 ? 7.0 : plateau;
    d.linear_regime.push_back(shear(1e-4, 0.87, g0, 0.1 * ratio, 0.1 * error));
    ++k;
  }
  return d;
}

// Issue 22: a preset without mu = 0 (n4000 on packings at rest) leaves claim 1 out; its rows say
// so rather than read as an open question of the data.
TEST(Claim1, APresetWithoutMuZeroDoesNotTestIt) {
  ReportData d = claim1(7.0, 0.01, 0.0, 1.0, 0.01);
  std::erase_if(d.linear_regime, [](const auto& s) { return s.mu == 0.0; });
  for (const ClaimRow& r : claim1_rows(d)) {
    EXPECT_EQ(r.verdict.outcome, N) << r.quantity;
    EXPECT_NE(r.verdict.detail.find("not tested at this preset: no mu = 0"), std::string::npos)
        << r.verdict.text();
  }
  ReportData d2 = claim2(1.0, 0.001);
  std::erase_if(d2.linear_regime, [](const auto& s) { return s.mu == 0.0; });
  EXPECT_NE(find(claim2_rows(d2), "[2] second plateau").verdict.detail.find("not tested at this preset"),
            std::string::npos);
}

TEST(Claim2, SecondPlateauAtTheFrictionlessValue) {
  EXPECT_EQ(outcome(claim2_rows(claim2(1.0, 0.001)), "[2] second plateau"), R);
  EXPECT_EQ(outcome(claim2_rows(claim2(2.0, 0.001)), "[2] second plateau"), D);
  EXPECT_EQ(outcome(claim2_rows(claim2(1.04, 0.02)), "[2] second plateau"), N);
}

// gamma_c per mu from the amplitude where G falls below 90% of its linear value.
ReportData gamma_c(double c_small, double c_large) {
  ReportData d;
  for (double mu : {1e-4, 1e-2}) {
    const double c = mu < 1e-3 ? c_small : c_large;
    for (double g0 : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3})
      d.linear_regime.push_back(shear(mu, 0.87, g0, g0 < c ? 0.5 : 0.2, 1e-6));
  }
  return d;
}

TEST(Claim2, LinearRangeNarrowsAsMuFalls) {
  EXPECT_EQ(outcome(claim2_rows(gamma_c(1e-6, 1e-4)), "[2] linear range"), R);
  EXPECT_EQ(outcome(claim2_rows(gamma_c(1e-4, 1e-6)), "[2] linear range"), D);
  EXPECT_EQ(outcome(claim2_rows(gamma_c(1e-5, 1e-5)), "[2] linear range"), N)
      << "equal gamma_c on a coarse grid cannot tell";
}

// Loops sigma(gamma) = k gamma for mu = 0, and for mu = 1e-6 a first branch k1 gamma up to
// 0.3 gamma_max and then slope k2.
Shear loop_shear(double mu, double k1, double k2) {
  Shear s = shear(mu, 0.87, 1e-6, 0.0, 0.0);
  for (int i = 0; i <= 40; ++i) {
    const double g = 1e-6 * i / 40.0;
    s.loop_strain.push_back(g);
    s.loop_stress.push_back(g <= 0.3e-6 ? k1 * g : k1 * 0.3e-6 + k2 * (g - 0.3e-6));
  }
  return s;
}

TEST(Claim2, LoopSecondBranchHasTheFrictionlessSlope) {
  auto verdict = [](double k1, double k2, double mu) {
    ReportData d;
    d.loops = {loop_shear(0.0, 0.07, 0.07), loop_shear(mu, k1, k2)};
    return outcome(claim2_rows(d), "[2] Fig 2 loop");
  };
  EXPECT_EQ(verdict(0.5, 0.07, 1e-6), R);
  EXPECT_EQ(verdict(0.5, 0.3, 1e-6), D);
  EXPECT_EQ(verdict(0.5, 0.07, 1e-4), N) << "mu above the paper's two-branch loop";
  EXPECT_EQ(verdict(0.5, 0.07, 1e-5), N) << "issue 21: mid-crossover at 1e-5, not the paper's 1e-6";
}

// ---- claim 3 -----------------------------------------------------------------------------------

// fig3: one sample, phi_c = 0.84 (grid step `step`), states from 0.835 to 0.87; G above phi_c
// from `model`; noise of relative size `noise`.
ReportData claim3(const std::function<double(double)>& model, double noise, double step = 1e-3,
                  double gamma0 = 1e-3) {
  ReportData d;
  d.jump_mu = 0.01;
  d.jump_phic = {{key(7), "s1", 0.01, 0.84, 3.8, 100, step / std::sqrt(12.0)}};
  std::mt19937 rng(3);
  std::normal_distribution<double> z;
  for (double phi : {0.835, 0.838, 0.84, 0.841, 0.843, 0.846, 0.85, 0.855, 0.86, 0.87}) {
    const double g = phi < 0.84 - 1e-9 ? 0.0 : model(phi - 0.84);
    d.jump.push_back(shear(0.01, phi, gamma0, g * (1.0 + noise * z(rng)), g * noise + 1e-12));
  }
  return d;
}

TEST(Claim3, JumpAgainstTheContinuousAlternative) {
  const auto step = [](double x) { return 0.2 + 2.0 * std::sqrt(x); };
  const auto convex = [](double x) { return 400.0 * (x + 5e-4) * (x + 5e-4); };
  EXPECT_EQ(outcome(claim3_rows(claim3(step, 1e-3, 1e-3, 1e-6)), "[3] jump"), R);
  EXPECT_EQ(outcome(claim3_rows(claim3(convex, 1e-3, 1e-3, 1e-6)), "[3] jump"), D);
  EXPECT_EQ(outcome(claim3_rows(claim3(step, 0.3, 1e-3, 1e-6)), "[3] jump"), N);
}

// Issue 37: the jump was judged at the preset's smallest gamma0 (1e-8), not at the paper's 1e-6
// (tex 285-287, Fig 3). It is judged at 1e-6 now, with a smaller gamma0 judged beside it and
// the two compared; without 1e-6 it is not tested.
TEST(Claim3, TheJumpIsJudgedAtThePapersGamma0WithTheSmallestBesideIt) {
  const auto step = [](double x) { return 0.2 + 2.0 * std::sqrt(x); };
  // At 1e-6 the step is smaller than at 1e-8 (1e-6 not linear at phi_c): both jumps resolved,
  // and their difference stated.
  ReportData d = claim3(step, 1e-3, 1e-3, 1e-6);
  for (Shear s : claim3([](double x) { return 0.6 + 2.0 * std::sqrt(x); }, 1e-3, 1e-3, 1e-8).jump)
    d.jump.push_back(s);
  const auto rows = claim3_rows(d);
  const ClaimRow& paper = find(rows, "[3] jump of G at phi_c at the paper's gamma0 = 1e-06");
  EXPECT_EQ(paper.verdict.outcome, R) << paper.verdict.text();
  const ClaimRow& small = find(rows, "[3] jump of G at phi_c at the smallest gamma0 = 1e-08 (below the paper's)");
  EXPECT_EQ(small.verdict.outcome, R) << small.verdict.text();
  EXPECT_NE(small.ours.find("they differ, so gamma0 = 1e-06 is not in the linear regime at phi_c"),
            std::string::npos) << small.ours;
  EXPECT_NE(find(rows, "[3] the jump shrinks").ours.find("vs at 1e-06"), std::string::npos)
      << find(rows, "[3] the jump shrinks").ours;
  // Only 1e-8 and 1e-3: the paper's jump is not tested; 1e-8 still judged.
  ReportData no_paper = claim3(step, 1e-3, 1e-3, 1e-8);
  const auto rows2 = claim3_rows(no_paper);
  const ClaimRow& absent = find(rows2, "[3] jump of G at phi_c at the paper's");
  EXPECT_EQ(absent.verdict.outcome, N);
  EXPECT_NE(absent.verdict.detail.find("not tested at this preset"), std::string::npos) << absent.verdict.text();
  EXPECT_EQ(outcome(rows2, "[3] jump of G at phi_c at the smallest"), R);
}

// The static method's saved states of sample s1 on a 1e-3 grid from 0.835: G_static above G_th
// = 1e-3 from phi_c = 0.84 on, except at the phis in `below` (states that lost rigidity again).
void add_statics(ReportData& d, const std::vector<double>& below) {
  d.jump_phic.front().g_th = 1e-3;
  for (int i = 0; i <= 35; ++i) {
    const double phi = 0.835 + 1e-3 * i;
    bool lost = false;
    for (double b : below) lost = lost || std::fabs(phi - b) < 1e-9;
    const double g = phi < 0.84 - 1e-9 || lost ? 0.0 : 0.2;
    d.statics.push_back({key(8), "s1", 0.01, phi, g, g, 0.0, g > 0.0 ? 0 : 1});
  }
}

// A step on one branch stays reproduced with the static states beside it; where saved states
// above and below G_th alternate past phi_c (here up to 0.846) the fitted states at 0.84-0.843
// are not on one branch and every claim-3 row is not resolved, naming the window.
TEST(Claim3, NonMonotoneOnsetIsNotOneBranch) {
  const auto step = [](double x) { return 0.2 + 2.0 * std::sqrt(x); };
  ReportData one = claim3(step, 1e-3, 1e-3, 1e-6);
  add_statics(one, {});
  EXPECT_EQ(outcome(claim3_rows(one), "[3] jump"), R) << find(claim3_rows(one), "[3] jump").verdict.text();
  ReportData alternating = claim3(step, 1e-3, 1e-3, 1e-6);
  add_statics(alternating, {0.842, 0.845});
  const auto rows = claim3_rows(alternating);
  EXPECT_EQ(outcome(rows, "[3] jump"), N);
  EXPECT_NE(find(rows, "[3] jump").verdict.text().find("non-monotone onset: 3 of the 8 states"), std::string::npos)
      << find(rows, "[3] jump").verdict.text();
  EXPECT_NE(find(rows, "[3] jump").ours.find("[0.84, 0.846), 4 of 6 states above G_th"), std::string::npos)
      << find(rows, "[3] jump").ours;
}

// phi_c's error enters every phi - phi_c: with a fine grid (1e-5) the exponent is resolved, with
// the coarse one (1e-3, against a nearest dphi of 1e-3) it is not.
TEST(Claim3, ExponentAtTheLargestAmplitude) {
  const auto linear = [](double x) { return 10.0 * x; };
  const auto square = [](double x) { return 100.0 * x * x; };
  const auto rowed = [](const ReportData& d) { return outcome(claim3_rows(d), "[3] exponent"); };
  EXPECT_EQ(rowed(claim3(linear, 1e-3, 1e-5)), R);
  EXPECT_EQ(rowed(claim3(square, 1e-3, 1e-5)), D);
  EXPECT_EQ(rowed(claim3(linear, 1e-3, 1e-3)), N) << "phi_c's grid error";
  EXPECT_EQ(rowed(claim3(linear, 0.2, 1e-5)), N) << "noise";
  // Issue 21: the exponent is the paper's at gamma0 = 1e-3; a preset without it does not test it.
  const auto rows = claim3_rows(claim3(linear, 1e-3, 1e-5, 1e-4));
  EXPECT_EQ(outcome(rows, "[3] exponent"), N);
  EXPECT_NE(find(rows, "[3] exponent").verdict.detail.find("not tested at this preset"), std::string::npos);
}

// ---- claim 4 -----------------------------------------------------------------------------------

// A point of the fit: its mu, phi - phi_c, gamma0 and G/G_lin (used, sample s1).
void add_point(Scaling& s, double mu, double dphi, double gamma0, double f, double reason = 0.0) {
  s.point_mu.push_back(mu), s.point_g_frictionless.push_back(NAN), s.point_sample.push_back("s1");
  s.point_phi.push_back(0.84 + dphi), s.point_dphi.push_back(dphi), s.point_gamma0.push_back(gamma0);
  s.point_f.push_back(f), s.point_reason.push_back(reason);
}

// The paper's fit: each of its dphi at two gamma0, one on each side of the crossover, per mu.
void add_papers_points(Scaling& s, double mu) {
  for (double dphi : {1e-4, 2e-4, 5e-4, 1e-3, 1e-2}) {
    add_point(s, mu, dphi, 1e-6, 0.95);
    add_point(s, mu, dphi, 1e-3, 0.2);
  }
}

ReportData scaling_data(double b1, double b1_error, bool converged, double used = 50) {
  ReportData d;
  Scaling s;
  s.key = key(1);
  s.b1 = b1, s.b1_error = b1_error, s.b2 = 0.9, s.b2_error = 0.01, s.a0 = -1.13, s.a0_error = 0.1;
  s.c = 1.13, s.c_error = 0.01, s.converged = converged, s.used = used, s.points = 60;
  add_papers_points(s, 0.01);
  add_papers_points(s, 1.0);
  d.scaling = s;
  return d;
}

TEST(Claim4, ScalingExponentsAgainstThePaper) {
  EXPECT_EQ(outcome(scaling_rows(scaling_data(1.00, 0.005, true)), "[4] scaling exponent b1"), R);
  EXPECT_EQ(outcome(scaling_rows(scaling_data(1.20, 0.01, true)), "[4] scaling exponent b1"), D);
  EXPECT_EQ(outcome(scaling_rows(scaling_data(1.01, 0.05, true)), "[4] scaling exponent b1"), N);
  EXPECT_EQ(outcome(scaling_rows(scaling_data(1.00, 0.005, false)), "[4] scaling exponent b1"), N);
  EXPECT_EQ(outcome(scaling_rows(scaling_data(1.00, 0.005, true, 9)), "[4] scaling exponent b1"), N);
}

// The n4000 gallery: 18 of the fit's 80 points are three-cycle shears still moving. The fit keeps
// them, and the row says how many, finding each point's shear by its state, gamma0 and omega;
// the verdict does not change.
TEST(Claim4, PointsFromShearsNotConvergedAreCountedInTheRow) {
  ReportData d = scaling_data(1.20, 0.01, true);
  d.methods.omega = 2e-3;
  const Scaling& s = *d.scaling;
  // The first point's shear moves 20% over its last cycle, the second's 1%; the third's
  // unconverged shear is at another omega (S1's), so it is not that point's.
  d.shears.push_back(shear(s.point_mu[0], s.point_phi[0], s.point_gamma0[0], 0.5, 0.1, "s1", 2e-3));
  d.shears.push_back(shear(s.point_mu[1], s.point_phi[1], s.point_gamma0[1], 0.5, 0.005, "s1", 2e-3));
  d.shears.push_back(shear(s.point_mu[2], s.point_phi[2], s.point_gamma0[2], 0.5, 0.1, "s1", 0.1));
  const ClaimRow& r = find(scaling_rows(d), "[4] scaling exponent b1");
  EXPECT_EQ(r.verdict.outcome, D);
  EXPECT_NE(r.ours.find("; 1 of them from shears not converged, kept)"), std::string::npos) << r.ours;
  d.shears.front().cycle_g.back() = d.shears.front().cycle_g[1];  // now converged
  EXPECT_EQ(find(scaling_rows(d), "[4] scaling exponent b1").ours.find("not converged"), std::string::npos);
}

// Issue 37: n4000 fit at dphi = 2e-3 and 1e-2 only, with mu = 1 barely past the crossover (2 of
// its 12 points below 0.9), and read "deviates". Not the paper's fit: not resolved, saying why
// and what the value rule gives on it.
TEST(Claim4, AFitOnAnotherGridIsNotThePapers) {
  ReportData d = scaling_data(1.20, 0.01, true);
  ASSERT_EQ(outcome(scaling_rows(d), "[4] scaling exponent b1"), D);
  Scaling& s = *d.scaling;
  s.point_mu.clear(), s.point_g_frictionless.clear(), s.point_sample.clear(), s.point_phi.clear();
  s.point_dphi.clear(), s.point_gamma0.clear(), s.point_f.clear(), s.point_reason.clear();
  for (double dphi : {2e-3, 1e-2}) {
    add_point(s, 0.01, dphi, 1e-6, 0.95), add_point(s, 0.01, dphi, 1e-3, 0.2);
    add_point(s, 1.0, dphi, 1e-6, 0.99), add_point(s, 1.0, dphi, 1e-3, 0.85);
  }
  auto rows = scaling_rows(d);
  const ClaimRow& r = find(rows, "[4] scaling exponent b1");
  EXPECT_EQ(r.verdict.outcome, N);
  EXPECT_NE(r.verdict.detail.find("not the paper's fit: mu = 0.01: phi - phi_c = 0.002, 0.01 (paper 0.0001, "
                                  "0.0002, 0.0005, 0.001, 0.01); mu = 1: phi - phi_c = 0.002, 0.01 (paper "
                                  "0.0001, 0.0002, 0.0005, 0.001, 0.01), the crossover not covered (G/G_lin "
                                  ">= 0.5 at every point); on this fit: deviates"),
            std::string::npos)
      << r.verdict.detail;
  // The paper's grid, with mu = 1 still on the plateau side: not the paper's fit either.
  d = scaling_data(1.20, 0.01, true);
  for (std::size_t i = 0; i < d.scaling->point_mu.size(); ++i)
    if (d.scaling->point_mu[i] == 1.0) d.scaling->point_f[i] = 0.9;
  rows = scaling_rows(d);
  EXPECT_EQ(outcome(rows, "[4] scaling exponent b1"), N);
  EXPECT_NE(find(rows, "[4] scaling exponent b1").verdict.detail.find("mu = 1: the crossover not covered"),
            std::string::npos) << find(rows, "[4] scaling exponent b1").verdict.detail;
}

// Issue 21: the scaling fit used states inside an onset window unflagged, and what it left out
// (G <= 0) vanished from the row.
TEST(Claim4, StatesInAnOnsetWindowAndPointsLeftOutAreStated) {
  ReportData d = scaling_data(1.00, 0.005, true);
  Scaling& s = *d.scaling;
  s.points = 4;
  s.used = 50;  // as the fit says; the points table below is a part of it
  s.point_mu.clear(), s.point_g_frictionless.clear(), s.point_sample.clear(), s.point_phi.clear();
  s.point_dphi.clear(), s.point_gamma0.clear(), s.point_f.clear(), s.point_reason.clear();
  for (double phi : {0.841, 0.843, 0.850, 0.860}) {
    add_point(s, 0.01, 1e-4, 1e-6, 0.95);
    s.point_phi.back() = phi;
  }
  add_papers_points(s, 0.01);  // the grid's points, at a state outside the window below
  for (std::size_t i = 4; i < s.point_phi.size(); ++i) s.point_phi[i] = 0.850;
  add_point(s, 0.01, 5e-3, 1e-6, 0.95, 4.0);
  s.point_phi.back() = 0.845;
  // One branch: G_static above G_th from 0.84 on.
  d.mu_phic = {{key(7), "s1", 0.01, 0.84, 3.8, 100, 1e-3 / std::sqrt(12.0), 1e-3}};
  for (int i = 0; i <= 30; ++i) {
    const double phi = 0.835 + 1e-3 * i;
    const double g = phi < 0.84 - 1e-9 ? 0.0 : 0.2;
    d.statics.push_back({key(8), "s1", 0.01, phi, g, g, 0.0, g > 0.0 ? 0 : 1});
  }
  auto rows = all_claims(d);
  EXPECT_EQ(outcome(rows, "[4] scaling exponent b1"), R) << find(rows, "[4] scaling exponent b1").verdict.text();
  EXPECT_NE(find(rows, "[4] scaling exponent b1").ours.find("left out: 1 with G <= 0"), std::string::npos)
      << find(rows, "[4] scaling exponent b1").ours;
  // The state at 0.842 lost rigidity again: 0.841 and 0.843 are inside the window [0.84, 0.843).
  for (auto& st : d.statics)
    if (std::fabs(st.phi - 0.842) < 1e-9) st.g = 0.0, st.status = 1;
  rows = all_claims(d);
  const ClaimRow& r = find(rows, "[4] scaling exponent b1");
  EXPECT_EQ(r.verdict.outcome, N);
  EXPECT_NE(r.verdict.detail.find("non-monotone onset: 1 of the 4 states"), std::string::npos) << r.verdict.text();
}

// ---- claim 5 -----------------------------------------------------------------------------------

// per_mu rows G0 = g0(mu) +- error, Z0 = z0(mu), and fit/line as fit_g0_dz fits it (weighted).
ReportData g0_data(const std::function<double(double)>& g0, double error,
                   const std::function<double(double)>& z0) {
  ReportData d;
  G0Dz z;
  z.key = key(3);
  std::vector<double> dz, g, e;
  for (double mu : {0.01, 0.03, 0.1, 0.3, 1.0}) {
    z.per_mu.push_back({mu, 10, 2, 0.84, z0(mu), 0.02, g0(mu), error, 0.5, 0.05, 7, true});
    dz.push_back(z0(mu) - 3.0), g.push_back(g0(mu)), e.push_back(error);
  }
  if (std::any_of(dz.begin(), dz.end(), [&](double v) { return v != dz.front(); })) {
    const analysis::LineFit l = analysis::fit_line(dz, g, e);
    z.line = {l.slope, l.slope_error, l.intercept, l.intercept_error, static_cast<double>(l.dof),
              static_cast<double>(l.n)};
  }
  d.g0 = z;
  return d;
}

TEST(Claim5, G0AboveZero) {
  const auto z = [](double mu) { return 3.9 - 0.2 * std::log10(mu); };
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data([](double) { return 0.3; }, 0.02, z)), "[5] G0(mu) > 0"), R);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data([](double mu) { return mu > 0.5 ? -0.3 : 0.3; }, 0.02, z)),
                    "[5] G0(mu) > 0"), D);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data([](double) { return 0.04; }, 0.11, z)), "[5] G0(mu) > 0"), N);
}

TEST(Claim5, G0FallsWithMu) {
  const auto z = [](double) { return 3.5; };
  const auto falling = [](double mu) { return 0.3 - 0.05 * std::log(mu); };
  const auto rising = [](double mu) { return 0.3 + 0.05 * std::log(mu) + 0.5; };
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(falling, 0.01, z)), "[5] G0 falls"), R);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(rising, 0.01, z)), "[5] G0 falls"), D);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(falling, 0.5, z)), "[5] G0 falls"), N);
}

TEST(Claim5, G0ProportionalToZ0MinusThree) {
  const auto z = [](double mu) { return 3.0 + 0.9 / (1.0 + 3.0 * mu); };
  const auto proportional = [&](double mu) { return 0.4 * (z(mu) - 3.0); };
  const auto offset = [&](double mu) { return 0.3 + 0.4 * (z(mu) - 3.0); };
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(proportional, 0.002, z)), "[5] G0 ∝ Z0 - 3"), R);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(offset, 0.002, z)), "[5] G0 ∝ Z0 - 3"), D);
  EXPECT_EQ(outcome(claim5_g0_rows(g0_data(proportional, 0.3, z)), "[5] G0 ∝ Z0 - 3"), N);
}

// Issue 21: Fig S6 drew fit_g0_dz's line while the report fitted its own. The row now reads the
// artifact's line: a line with an offset is judged as that line, whatever the per-mu rows say.
TEST(Claim5, G0LineIsTheFitsOwn) {
  const auto z = [](double mu) { return 3.0 + 0.9 / (1.0 + 3.0 * mu); };
  ReportData d = g0_data([&](double mu) { return 0.4 * (z(mu) - 3.0); }, 0.002, z);
  d.g0->line.intercept = 0.3;  // as if the artifact's fit said so
  const auto rows = claim5_g0_rows(d);
  EXPECT_EQ(outcome(rows, "[5] G0 ∝ Z0 - 3"), D) << find(rows, "[5] G0 ∝ Z0 - 3").ours;
  EXPECT_NE(find(rows, "[5] G0 ∝ Z0 - 3").ours.find("G0 = (0.3"), std::string::npos);
  d.g0->line = {};
  EXPECT_EQ(outcome(claim5_g0_rows(d), "[5] G0 ∝ Z0 - 3"), N) << "no stored line: not refitted";
}

// S5: two samples per mu, phi_c(mu) and Z0(mu), grid step 5e-4.
ReportData phic_data(const std::function<double(double)>& phi_c, double spread,
                     const std::function<double(double)>& z0) {
  ReportData d;
  int k = 0;
  for (double mu : {0.01, 0.03, 0.1, 0.3, 1.0})
    for (int s = 0; s < 2; ++s)
      d.mu_phic.push_back({key(k++), sample_name(k), mu, phi_c(mu) + (s ? spread : -spread),
                      z0(mu) + (s ? spread : -spread), 100, 5e-4 / std::sqrt(12.0)});
  return d;
}

TEST(Claim5, PhiCAtMu001AndItsGridError) {
  const auto z = [](double) { return 3.5; };
  EXPECT_EQ(outcome(phic_rows(phic_data([](double) { return 0.8395; }, 0.0, z)), "[3,5] phi_c"), R)
      << "equal samples: the error is the grid's, not 0";
  EXPECT_EQ(outcome(phic_rows(phic_data([](double) { return 0.80; }, 0.0, z)), "[3,5] phi_c"), D);
  EXPECT_EQ(outcome(phic_rows(phic_data([](double) { return 0.836; }, 0.002, z)), "[3,5] phi_c"), N);
  const auto rows = phic_rows(phic_data([](double) { return 0.8395; }, 0.0, z));
  const ClaimRow& r = find(rows, "[3,5] phi_c");
  EXPECT_NE(r.ours.find("±"), std::string::npos) << r.ours << ": phi_c is never exact";
}

// Issue 37: G0 + A dphi^a with a free trades G0 against a: G0(mu = 1) read -0.054 ± 0.056 while
// G_static at phi_c(1) is 0.018. G0 is reported as the static limit at phi_c too, and the row
// says where the two disagree.
TEST(Claim5, G0AlsoAsTheStaticLimitAtPhiC) {
  ReportData d = g0_data([](double mu) { return mu < 0.5 ? 0.3 : -0.054; }, 0.01, [](double) { return 3.5; });
  int k = 100;
  for (double mu : {0.01, 1.0})
    for (const char* sample : {"a", "b"}) {
      const std::string name = std::string(sample) + fmt(mu);
      d.mu_phic.push_back({key(k++), name, mu, 0.84, 3.5, 1, 1e-4 / std::sqrt(12.0), 1e-3});
      const double g = mu < 0.5 ? 0.30 : 0.018;
      d.statics.push_back({key(k), name, mu, 0.8399, 0.0, 0.0, 0, 1});
      d.statics.push_back({key(k), name, mu, 0.84, g + (sample[0] == 'a' ? 1e-4 : -1e-4), g, 0, 0});
      d.statics.push_back({key(k), name, mu, 0.8401, g + 1e-3, g, 0, 0});
    }
  const auto rows = claim5_g0_rows(d);
  const ClaimRow& r = find(rows, "[5] G0(mu) > 0, as the static limit at phi_c");
  EXPECT_EQ(r.verdict.outcome, R) << r.ours << " " << r.verdict.text();
  EXPECT_NE(r.ours.find("mu = 1: 0.018"), std::string::npos) << r.ours;
  EXPECT_NE(r.ours.find("the fit's G0 disagrees: mu = 1: fit minus static -0.072"), std::string::npos) << r.ours;
  EXPECT_EQ(r.ours.find("mu = 0.01: fit minus"), std::string::npos) << r.ours;
  // The fit's own row stays what the fit says.
  EXPECT_EQ(outcome(rows, "[5] G0(mu) > 0"), D);
}

TEST(Claim5, PhiCAndZ0FallWithMu) {
  const auto falling = [](double mu) { return 0.82 - 0.005 * std::log(mu); };
  const auto rising = [](double mu) { return 0.82 + 0.005 * std::log(mu); };
  const auto flat = [](double) { return 0.83; };
  const auto z = [](double) { return 3.5; };
  EXPECT_EQ(outcome(phic_rows(phic_data(falling, 1e-4, z)), "[5] phi_c falls"), R);
  EXPECT_EQ(outcome(phic_rows(phic_data(rising, 1e-4, z)), "[5] phi_c falls"), D);
  EXPECT_EQ(outcome(phic_rows(phic_data(flat, 0.003, z)), "[5] phi_c falls"), N);
}

// Issue 21: a slope in ln mu read "falls" across a peak (Z0 = 3.28 at mu = 0.01, 3.42 at 0.1,
// then falling), and never asked for the value as mu -> 0.
TEST(Claim5, Z0FallsFromFourMonotonically) {
  const auto flat = [](double) { return 0.83; };
  const auto falling = [](double mu) { return 3.1 - 0.2 * std::log(mu); };  // 4.02 at 0.01
  auto rows = phic_rows(phic_data(flat, 0.001, falling));
  EXPECT_EQ(outcome(rows, "[5] Z0 falls monotonically"), R);
  EXPECT_EQ(outcome(rows, "[5] Z0 as mu -> 0"), R) << find(rows, "[5] Z0 as mu -> 0").verdict.text();
  // A peak at mu = 0.1 whose overall slope in ln mu is still negative.
  const auto peaked = [](double mu) {
    return mu < 0.05 ? 3.28 + 0.05 * std::log10(mu / 0.01) : mu < 0.2 ? 3.42 : 3.42 - 0.5 * std::log10(mu / 0.1);
  };
  rows = phic_rows(phic_data(flat, 0.001, peaked));
  EXPECT_EQ(outcome(rows, "[5] Z0 falls monotonically"), D) << find(rows, "[5] Z0 falls monotonically").ours;
  EXPECT_EQ(outcome(rows, "[5] Z0 as mu -> 0"), D) << "3.28 against 4 ± 0.2";
  // No mu as small as the paper's smallest: not tested, never a verdict.
  ReportData big = phic_data(flat, 0.001, falling);
  std::erase_if(big.mu_phic, [](const Phic& f) { return f.mu < 0.05; });
  const auto big_rows = phic_rows(big);
  const ClaimRow& r = find(big_rows, "[5] Z0 as mu -> 0");
  EXPECT_EQ(r.verdict.outcome, N);
  EXPECT_NE(r.verdict.detail.find("not tested at this preset"), std::string::npos) << r.verdict.detail;
}

// Issue 37: "Z0 falls monotonically" read reproduced on one step (two mu), where "phi_c falls"
// and "G0 falls" ask for min_trend_mu values.
TEST(Claim5, Z0FallingIsATrendOfAtLeastThreeMu) {
  const auto flat = [](double) { return 0.83; };
  const auto falling = [](double mu) { return 3.1 - 0.2 * std::log(mu); };
  ReportData two = phic_data(flat, 0.001, falling);
  std::erase_if(two.mu_phic, [](const Phic& f) { return std::fabs(f.mu - 0.01) > 1e-12 && std::fabs(f.mu - 1.0) > 1e-12; });
  const auto rows = phic_rows(two);
  const ClaimRow& r = find(rows, "[5] Z0 falls monotonically");
  EXPECT_EQ(r.verdict.outcome, N) << r.ours;
  EXPECT_NE(r.verdict.detail.find("2 values of mu (< 3)"), std::string::npos) << r.verdict.detail;
  EXPECT_NE(r.ours.find("steps of Z0: 0.01 -> 1: "), std::string::npos) << r.ours;
}

// ---- claim 6 -----------------------------------------------------------------------------------

// S1: one state, omega = 1e-4 .. 1e-1; G'' = A omega^slope, G = 0.3 (1 + tilt log10 omega).
ReportData claim6(double slope, double noise, double tilt) {
  ReportData d;
  d.omega_mu = 1.0;
  d.omega_gamma0 = 1e-7;
  std::mt19937 rng(5);
  std::normal_distribution<double> z;
  for (double w : {1e-4, 1e-3, 1e-2, 1e-1}) {
    const double g = 0.3 * (1.0 + tilt * (4.0 + std::log10(w)));
    d.omega.push_back(shear(1.0, 0.85, 1e-7, g, 1e-4, "s1", w,
                         2.0 * std::pow(w, slope) * std::exp(noise * z(rng))));
  }
  return d;
}

TEST(Claim6, LossModulusProportionalToOmega) {
  EXPECT_EQ(outcome(claim6_rows(claim6(1.0, 0.001, 0.0)), "[6] slope"), R);
  EXPECT_EQ(outcome(claim6_rows(claim6(2.0, 0.001, 0.0)), "[6] slope"), D);
  EXPECT_EQ(outcome(claim6_rows(claim6(1.0, 1.0, 0.0)), "[6] slope"), N);
}

// Issue 21: a G'' <= 0 (the two-cycle quick gallery had one at omega = 1e-3) left the slope
// without a word.
TEST(Claim6, ALossModulusAtOrBelowZeroIsCounted) {
  ReportData d = claim6(1.0, 0.001, 0.0);
  d.omega[1].g_loss = -1.6e-5;
  const auto rows = claim6_rows(d);
  EXPECT_NE(find(rows, "[6] slope").ours.find("left out: 1 with G'' <= 0"), std::string::npos)
      << find(rows, "[6] slope").ours;
  EXPECT_EQ(find(claim6_rows(claim6(1.0, 0.001, 0.0)), "[6] slope").ours.find("left out"), std::string::npos);
}

TEST(Claim6, StorageModulusFlatBelowOneHundredth) {
  EXPECT_EQ(outcome(claim6_rows(claim6(1.0, 0.001, 0.001)), "[6] spread"), R);
  EXPECT_EQ(outcome(claim6_rows(claim6(1.0, 0.001, 0.3)), "[6] spread"), D);
  // G the same at every omega: a spread of 0 whose 2σ interval reaches below 0 is below the band
  // (the spread is >= 0 by construction; it said "not resolved" before).
  EXPECT_EQ(outcome(claim6_rows(claim6(1.0, 0.001, 0.0)), "[6] spread"), R);
  ReportData d = claim6(1.0, 0.001, 0.09);  // spread 0.09 with errors 0.02: undecided
  for (auto& s : d.omega) s.cycle_g = {s.g + 1.0, s.g + 0.004, s.g};
  EXPECT_EQ(outcome(claim6_rows(d), "[6] spread"), N);
}

// Issue 37: two states 4σ apart (n4000: 1.348 ± 0.091 and 0.972 ± 0.008) were combined by a
// weighted mean without scaling, and read reproduced; under the report's one rule (Combine.h)
// the scatter sets the error, at dof n - 1 = 1.
TEST(Claim6, StatesThatDisagreeAreCombinedByTheOneRule) {
  ReportData d = claim6(0.95, 0.001, 0.0);
  ReportData other = claim6(1.05, 0.001, 0.0);
  for (Shear s : other.omega) {
    s.phi = 0.86;
    d.omega.push_back(s);
  }
  const auto rows = claim6_rows(d);
  const ClaimRow& r = find(rows, "[6] slope");
  EXPECT_EQ(r.verdict.outcome, N) << r.ours << " " << r.verdict.text();
  EXPECT_NE(r.how.find("error scaled by its square root, dof n-1"), std::string::npos) << r.how;
  // Each state alone is decided: the combination, not the data, left it open.
  EXPECT_EQ(outcome(claim6_rows(claim6(0.95, 0.001, 0.0)), "[6] slope"), R);
}

// Issue 37: S1/S2's omega = 0.1 shear did not converge (G per cycle 0.199, 0.181, 0.169) and
// still entered the slope.
TEST(Claim6, AShearThatDidNotConvergeIsLeftOutOfTheSlopeAndCounted) {
  ReportData d = claim6(1.0, 0.001, 0.0);
  d.omega.push_back(d.omega.back());
  d.omega.back().omega = 0.3;
  d.omega.back().g_loss = 50.0;  // far off the power law: it would move the slope
  d.omega.back().cycle_g = {0.199, 0.181, 0.169};
  const auto rows = claim6_rows(d);
  const ClaimRow& r = find(rows, "[6] slope");
  EXPECT_NE(r.ours.find("left out: 1 not converged"), std::string::npos) << r.ours;
  EXPECT_EQ(r.verdict.outcome, R) << r.ours;
}

// ---- claim 7 -----------------------------------------------------------------------------------

ReportData exponent_data(double a, double error) {
  ReportData d = g0_data([](double) { return 0.3; }, 0.01, [](double) { return 3.5; });
  for (auto& r : d.g0->per_mu) {
    r.a = a;
    r.a_error = error * std::sqrt(5.0);  // five mu: the mean's error is `error`
  }
  return d;
}

// The same parts give claim 7 the same number as the one rule gives anywhere (Combine.h).
TEST(Claim7, TheExponentIsCombinedByTheOneRule) {
  ReportData d = exponent_data(0.5, 0.01);
  d.g0->per_mu.resize(2);
  d.g0->per_mu[0].a = 0.468, d.g0->per_mu[0].a_error = 0.049, d.g0->per_mu[0].dof = 3;
  d.g0->per_mu[1].a = 0.286, d.g0->per_mu[1].a_error = 0.070, d.g0->per_mu[1].dof = 3;
  const Combined c = combine({{0.468, 0.049, 3}, {0.286, 0.070, 3}});
  const auto rows = exponent_rows(d);
  const ClaimRow& r = find(rows, "[7]");
  EXPECT_EQ(r.ours.rfind(fmt_pm(c.estimate), 0), 0u) << r.ours << " vs " << fmt_pm(c.estimate);
  EXPECT_NE(r.how.find(combine_text(c)), std::string::npos) << r.how;
}

TEST(Claim7, ExponentAgainstBothReadingsInOneRow) {
  const auto rows = [](double a, double e) { return exponent_rows(exponent_data(a, e)); };
  EXPECT_EQ(rows(0.52, 0.002).size(), 1u);
  EXPECT_EQ(outcome(rows(0.52, 0.002), "[7]"), R);
  EXPECT_EQ(outcome(rows(0.28, 0.01), "[7]"), D);
  const Verdict v = find(rows(0.55, 0.02), "[7]").verdict;  // [0.51, 0.59]
  EXPECT_EQ(v.outcome, N) << v.text();
  EXPECT_NE(v.detail.find("supplement ± 0.1: reproduced"), std::string::npos) << v.detail;
}

// Issue 37: "phi_c ~ 0.84" read as ± 0.005, claim 1's ± 0.1 and claim 3's exponent ± 0.1 are our
// readings; the paper column says so, and the paper's own bands (b1's ± 0.02) do not.
TEST(Claims, BandsThePaperDoesNotGiveAreMarkedOurs) {
  const auto flat = [](double) { return 0.83; };
  const auto z = [](double) { return 3.5; };
  const auto ours = [](const std::vector<ClaimRow>& rows, const std::string& start) {
    return find(rows, start).paper.find("our band: the paper gives none") != std::string::npos;
  };
  const auto phic = phic_rows(phic_data(flat, 0.001, z));
  EXPECT_TRUE(ours(phic, "[3,5] phi_c(mu = 0.01)")) << find(phic, "[3,5] phi_c(mu = 0.01)").paper;
  const auto c1 = claim1_rows(claim1_amplitudes({7, 5, 2, 1.02}, 0.01));
  EXPECT_TRUE(ours(c1, "[1] G(mu>0)/G(mu=0) falls toward 1"));
  EXPECT_NE(find(c1, "[1] spread").paper.find("our band"), std::string::npos);
  const auto c3 = claim3_rows(claim3([](double x) { return 10.0 * x; }, 1e-3, 1e-5));
  EXPECT_TRUE(ours(c3, "[3] exponent"));
  const auto c6 = claim6_rows(claim6(1.0, 0.001, 0.0));
  EXPECT_TRUE(ours(c6, "[6] slope"));
  const auto c4 = scaling_rows(scaling_data(1.0, 0.005, true));
  EXPECT_FALSE(ours(c4, "[4] scaling exponent b1")) << "the paper gives 1.00 ± 0.02";
}

// ---- the rest ----------------------------------------------------------------------------------

TEST(Claims, EveryClaimHasARowWhenNothingWasRun) {
  const auto rows = all_claims(ReportData{});
  EXPECT_GE(rows.size(), 14u);
  for (const auto& r : rows) EXPECT_EQ(r.verdict.outcome, N) << r.quantity;
}

TEST(Claims, ProtocolTableGroupsByMuAndTRelax) {
  ReportData d;
  d.mu_phic = {{key(1), "a", 0.01, 0.840, 3.8, 100}, {key(2), "b", 0.01, 0.842, 3.9, 100},
          {key(5), "e", 0.01, 0.841, 3.8, 100}};
  d.protocol_phic = {{key(3), "c", 0.01, 0.830, 3.6, 20}, {key(4), "d", 0.01, 0.831, 3.7, 20},
              {key(6), "f", 0.01, 0.8305, 3.7, 20}};
  const auto rows = protocol_rows(d);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[1].phi_c, 0.841, 1e-12);
  EXPECT_NE(protocol_sentence(rows).find("depend on the relaxation protocol"), std::string::npos)
      << protocol_sentence(rows);
}

// Issue 21: with two samples each, a shift in the same direction at every mu read "within the
// sample spread, no protocol dependence resolved", hiding that phi_c rose in every pair.
TEST(Claims, ProtocolSentenceSaysWhatTheDataShow) {
  ReportData d;
  int k = 0;
  for (double mu : {0.01, 0.1, 1.0}) {
    d.mu_phic.push_back({key(k++), sample_name(k), mu, 0.840, 3.8, 100});
    d.mu_phic.push_back({key(k++), sample_name(k), mu, 0.842, 3.8, 100});
    d.protocol_phic.push_back({key(k++), sample_name(k), mu, 0.839, 3.8, 20});
    d.protocol_phic.push_back({key(k++), sample_name(k), mu, 0.8405, 3.8, 20});
  }
  const std::string s = protocol_sentence(protocol_rows(d));
  EXPECT_NE(s.find("rose at every one of the 3 (mu, rule)"), std::string::npos) << s;
  EXPECT_NE(s.find("No single shift is resolved"), std::string::npos) << s;
  EXPECT_NE(s.find("every one points the same way"), std::string::npos) << s;
}

TEST(Claims, ProtocolTableSeparatesTheRulesAtOneTRelax) {
  ReportData d;
  const double e = 1e-4 / std::sqrt(12.0);
  d.mu_phic = {{key(1), "a", 1.0, 0.827, 3.1, 1, e, 1e-3, "rest 0.001/1e-08"},
          {key(2), "b", 1.0, 0.829, 3.2, 1, e, 1e-3, "rest 0.001/1e-08"}};
  d.protocol_phic = {{key(3), "c", 1.0, 0.818, 3.0, 1, e, 1e-3, "rest 0.01/1e-07"},
              {key(4), "d", 1.0, 0.819, 3.0, 1, e, 1e-3, "rest 0.01/1e-07"}};
  const auto rows = protocol_rows(d);
  ASSERT_EQ(rows.size(), 2u) << "same mu and t_relax_min, two rules";
  EXPECT_EQ(rows[0].rule, "rest 0.001/1e-08");
  EXPECT_NEAR(rows[0].phi_c, 0.828, 1e-12);
  EXPECT_NEAR(rows[1].phi_c, 0.8185, 1e-12);
  // The shifts are taken within one rule, from its shortest to its longest t_relax_min.
  EXPECT_NE(protocol_sentence(rows).find("No value of mu was run under more than one t_relax_min"),
            std::string::npos)
      << protocol_sentence(rows);
}

// report.t_relax_N: rows of one (mu, rule, t_relax_min) at two N are two rows, and a shift is
// taken within one N.
TEST(Claims, ProtocolTableSeparatesTheN) {
  ReportData d;
  const double e = 1e-4 / std::sqrt(12.0);
  d.mu_phic = {{key(1), "a", 1.0, 0.835, 3.1, 1, e, 1e-3, "rest 0.001/1e-08", 4000}};
  d.protocol_phic = {{key(2), "b", 1.0, 0.831, 3.1, 1, e, 1e-3, "rest 0.001/1e-08", 1000},
              {key(3), "c", 1.0, 0.807, 3.0, 20, e, 1e-3, "cold", 1000}};
  const auto rows = protocol_rows(d);
  ASSERT_EQ(rows.size(), 3u) << "the rule at two N, and the cold rule";
  EXPECT_EQ(rows[0].disks, 1000);
  EXPECT_NEAR(rows[1].phi_c, 0.831, 1e-12);
  EXPECT_EQ(rows[2].disks, 4000);
  EXPECT_NEAR(rows[2].phi_c, 0.835, 1e-12);
  d.protocol_phic.push_back({key(4), "d", 1.0, 0.8351, 3.1, 20, e, 1e-3, "rest 0.001/1e-08", 4000});
  const auto shifts = protocol_shifts(protocol_rows(d));
  ASSERT_EQ(shifts.size(), 1u) << "t_relax_min 1 and 20 of one rule at N = 4000 only";
  EXPECT_EQ(shifts[0].disks, 4000);
  EXPECT_NEAR(shifts[0].shift, 1e-4, 1e-12);
}

// The tau per step below phi_c of a row: the mean over its samples that have one (a sample with
// no saved state below its phi_c has NaN, and is left out, not taken as 0); the rows of FIRE and
// of the rule of rest by the dynamics at the same tolerances are two rows.
TEST(Claims, ProtocolTableMeansTheRelaxationPerStepOfItsSamples) {
  ReportData d;
  const double e = 1e-4 / std::sqrt(12.0);
  d.protocol_phic = {{key(1), "a", 1.0, 0.827, 3.1, 1, e, 1e-3, "rest 0.001/1e-08", 1000, 200.0},
              {key(2), "b", 1.0, 0.829, 3.2, 1, e, 1e-3, "rest 0.001/1e-08", 1000, 240.0},
              {key(3), "c", 1.0, 0.826, 3.1, 1, e, 1e-3, "fire 0.001/1e-08", 1000, 60.0},
              {key(4), "d", 1.0, 0.828, 3.1, 1, e, 1e-3, "fire 0.001/1e-08", 1000, NAN}};
  const auto rows = protocol_rows(d);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rule, "fire 0.001/1e-08");
  EXPECT_EQ(rows[0].samples, 2u);
  EXPECT_DOUBLE_EQ(rows[0].relax_per_step, 60.0);
  EXPECT_EQ(rows[1].rule, "rest 0.001/1e-08");
  EXPECT_DOUBLE_EQ(rows[1].relax_per_step, 220.0);
  d.protocol_phic.resize(1);
  d.protocol_phic[0].relax_per_step = NAN;
  EXPECT_TRUE(std::isnan(protocol_rows(d)[0].relax_per_step)) << "no sample has one";
}

// docs/report.md prints every threshold, by name and value.
TEST(Thresholds, DocsReportPrintsEveryOne) {
  std::ifstream in(std::string(FJ_SOURCE_DIR) + "/docs/report.md");
  const std::string doc{std::istreambuf_iterator<char>(in), {}};
  ASSERT_FALSE(doc.empty());
  for (const Threshold& t : kThresholds)
    EXPECT_NE(doc.find("| `" + std::string(t.name) + "` | " + fmt(t.value) + " |"), std::string::npos)
        << t.name << " = " << fmt(t.value) << " is not in docs/report.md's table";
}

}  // namespace
}  // namespace fj::report
