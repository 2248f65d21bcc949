// The claim rules on synthetic rows whose verdict is known: reproduced, deviates, not resolved.

#include <gtest/gtest.h>

#include <cmath>

#include "report/Claims.h"
#include "report/Stats.h"
#include "report/Verdict.h"

namespace fj::report {
namespace {

std::string key(int k) { return std::string(63, 'a') + static_cast<char>('0' + k % 10); }

// "s<k>", appended piecewise: "x" + string trips GCC 12's -Wrestrict false positive.
std::string sample_name(int k) {
  std::string t = "s";
  t += std::to_string(k);
  return t;
}

Shear shear(double mu, double phi, double gamma0, double g, const std::string& sample = "s1",
            double omega = 1e-4, double g_loss = 0.0) {
  static int n = 0;
  return {key(n++), sample, mu, phi, gamma0, omega, g, g_loss, {}, {}, {g}};
}

const ClaimRow& find(const std::vector<ClaimRow>& rows, const std::string& start) {
  for (const auto& r : rows)
    if (r.quantity.rfind(start, 0) == 0) return r;
  throw std::runtime_error("no row " + start);
}

TEST(Verdict, ValueWithinTwoSigmaIsReproducedBeyondDeviates) {
  EXPECT_EQ(judge_value(1.03, 0.01, 1.00, 0.02).outcome, Outcome::kReproduced);  // 1.3 sigma
  const Verdict v = judge_value(1.10, 0.01, 1.00, 0.02);                        // 4.5 sigma
  EXPECT_EQ(v.outcome, Outcome::kDeviates);
  EXPECT_NE(v.text().find("4.5 sigma"), std::string::npos) << v.text();
  EXPECT_NE(v.text().find("10%"), std::string::npos) << v.text();
  EXPECT_EQ(judge_value(NAN, 0.01, 1.0, 0.02).outcome, Outcome::kNotResolved);
}

TEST(Verdict, TrendNeedsTheRightSignAtTwoSigmaAndEnoughPoints) {
  EXPECT_EQ(judge_trend(-1.0, 0.2, 5, -1).outcome, Outcome::kReproduced);
  EXPECT_EQ(judge_trend(1.0, 0.2, 5, -1).outcome, Outcome::kDeviates);
  EXPECT_EQ(judge_trend(-1.0, 0.8, 5, -1).outcome, Outcome::kNotResolved);
  EXPECT_EQ(judge_trend(-1.0, 0.1, 2, -1).outcome, Outcome::kNotResolved);
}

TEST(Verdict, FormatsValueAndErrorToTheErrorsDigits) {
  EXPECT_EQ(fmt_pm(1.0012, 0.021), "1.001 ± 0.021");
  EXPECT_EQ(fmt_pm(0.52, NAN), "0.52");
}

TEST(Stats, LineRecoversSlopeWithAnError) {
  const Line l = fit_line({0, 1, 2, 3}, {1, 3.1, 4.9, 7.0});
  EXPECT_NEAR(l.slope, 1.98, 1e-9);
  EXPECT_GT(l.slope_error, 0.0);
  EXPECT_TRUE(std::isnan(fit_line({0, 1}, {0, 1}).slope_error));
}

ReportData scaling_data(double b1, bool converged) {
  ReportData d;
  Scaling s;
  s.key = key(1);
  s.b1 = b1, s.b1_error = 0.01, s.b2 = 0.9, s.b2_error = 0.01, s.a0 = -1.13, s.a0_error = 0.1;
  s.c = 1.13, s.c_error = 0.01, s.converged = converged, s.used = 50, s.points = 60;
  d.scaling = s;
  return d;
}

TEST(Claims, ScalingExponentsAgainstThePaper) {
  EXPECT_EQ(find(scaling_rows(scaling_data(1.01, true)), "[4] scaling exponent b1").verdict.outcome,
            Outcome::kReproduced);
  EXPECT_EQ(find(scaling_rows(scaling_data(1.20, true)), "[4] scaling exponent b1").verdict.outcome,
            Outcome::kDeviates);
  EXPECT_EQ(find(scaling_rows(scaling_data(1.00, false)), "[4] scaling exponent b1").verdict.outcome,
            Outcome::kNotResolved);
  const auto absent = scaling_rows(ReportData{});
  ASSERT_EQ(absent.size(), 4u);
  for (const auto& r : absent) EXPECT_NE(r.verdict.text().find("not run in this preset"), std::string::npos);
}

// Fig 1 at phi = 0.87: mu > 0 at 2.0 in the linear regime, mu = 0 at 1.0, all meeting at large
// gamma0; the small mu drops onto the frictionless plateau.
ReportData fig1_data(double g_small_mu) {
  ReportData d;
  d.fig1_phi = 0.87;
  const double gammas[] = {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};
  const double g_fl[] = {1.0, 1.0, 1.0, 1.0, 0.8, 0.3};
  for (int k = 0; k < 6; ++k) {
    d.fig1.push_back(shear(0.0, 0.87, gammas[k], g_fl[k], "s0"));
    // mu = 1e-2: linear until 1e-5, then down onto the common branch.
    const double g2[] = {2.0, 2.0, 2.0, 1.9, 1.2, 0.31};
    d.fig1.push_back(shear(1e-2, 0.87, gammas[k], g2[k], "s2"));
    // mu = 1e-5: leaves early, sits on G(mu = 0) (the second plateau).
    const double g5[] = {g_small_mu, 1.0, 1.0, 1.0, 0.8, 0.3};
    d.fig1.push_back(shear(1e-5, 0.87, gammas[k], g5[k], "s5"));
  }
  d.fig1.push_back(shear(1e-2, 0.80, 1e-8, 9.0, "s2"));  // another phi: ignored
  return d;
}

TEST(Claims, Claim1LinearRegimeAboveFrictionlessAndEqualAtLargeAmplitude) {
  const auto rows = claim1_rows(fig1_data(2.05));
  EXPECT_EQ(find(rows, "[1] G(mu>0)/G(mu=0), linear").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[1] spread of G").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[1] G(mu>0)/G(mu=0) at the largest").verdict.outcome, Outcome::kReproduced);
  // mu = 1e-5 at the frictionless value even at the smallest gamma0: claim 1 fails.
  const auto bad = claim1_rows(fig1_data(1.0));
  EXPECT_EQ(find(bad, "[1] G(mu>0)/G(mu=0), linear").verdict.outcome, Outcome::kDeviates);
  EXPECT_EQ(find(bad, "[1] spread of G").verdict.outcome, Outcome::kDeviates);
  EXPECT_EQ(find(claim1_rows(ReportData{}), "[1] spread").verdict.outcome, Outcome::kNotResolved);
}

TEST(Claims, Claim2SecondPlateauAndNarrowingLinearRange) {
  const auto rows = claim2_rows(fig1_data(2.05));
  const ClaimRow& p = find(rows, "[2] second plateau");
  EXPECT_EQ(p.verdict.outcome, Outcome::kReproduced) << p.verdict.text() << " " << p.ours;
  EXPECT_EQ(p.ours, "at mu = 1e-05");
  EXPECT_EQ(find(rows, "[2] linear range narrows").verdict.outcome, Outcome::kReproduced);
  // No first plateau above mu = 0 at 1e-5: no second plateau either.
  EXPECT_EQ(find(claim2_rows(fig1_data(1.0)), "[2] second plateau").verdict.outcome, Outcome::kDeviates);
}

TEST(Claims, Claim2LoopSecondBranchHasTheFrictionlessSlope) {
  ReportData d;
  Shear fl = shear(0.0, 0.87, 1e-6, 1.0), fr = shear(1e-6, 0.87, 1e-6, 1.5);
  Shear large_mu = fr;
  large_mu.mu = 1e-2;
  for (int k = 0; k <= 100; ++k) {
    const double g = 2e-6 * k / 100.0;
    fl.loop_strain.push_back(g);
    fl.loop_stress.push_back(1.0 * g);
    fr.loop_strain.push_back(g);
    // slope 2 up to 0.5 gamma_max, then the frictionless slope 1
    fr.loop_stress.push_back(g < 1e-6 ? 2.0 * g : 2e-6 + (g - 1e-6));
  }
  d.fig2 = {fl, fr};
  const ClaimRow& r = find(claim2_rows(d), "[2] Fig 2 loop");
  EXPECT_EQ(r.verdict.outcome, Outcome::kReproduced) << r.verdict.text() << " " << r.ours;
  // Frictional loop with one slope throughout: the first branch is not steeper.
  for (std::size_t k = 0; k < d.fig2[1].loop_stress.size(); ++k)
    d.fig2[1].loop_stress[k] = d.fig2[1].loop_strain[k];
  EXPECT_EQ(find(claim2_rows(d), "[2] Fig 2 loop").verdict.outcome, Outcome::kDeviates);
  // Only mu = 1e-2 beside mu = 0: the paper shows no second branch there.
  d.fig2 = {fl, large_mu};
  EXPECT_EQ(find(claim2_rows(d), "[2] Fig 2 loop").verdict.outcome, Outcome::kNotResolved);
}

ReportData fig3_data(double jump_small) {
  ReportData d;
  d.fig3_mu = 0.01;
  d.fig3_phic.push_back({key(7), "s1", 0.01, 0.84, 3.9, 1000});
  for (double phi : {0.83, 0.835, 0.84, 0.85, 0.86, 0.88}) {
    const double dphi = phi - 0.84;
    // gamma0 = 1e-6: a step of jump_small then linear; 1e-3: G ~ dphi, no step.
    d.fig3.push_back(shear(0.01, phi, 1e-6, dphi < -1e-9 ? 0.0 : jump_small + 5.0 * dphi));
    d.fig3.push_back(shear(0.01, phi, 1e-3, dphi <= 1e-9 ? 0.0 : 5.0 * dphi));
  }
  return d;
}

TEST(Claims, Claim3JumpAtPhicShrinksWithAmplitude) {
  const auto rows = claim3_rows(fig3_data(0.1));
  EXPECT_EQ(find(rows, "[3] jump of G").verdict.outcome, Outcome::kReproduced) << find(rows, "[3] jump").ours;
  EXPECT_EQ(find(rows, "[3] the jump shrinks").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[3] exponent of G ~ (phi - phi_c)").verdict.outcome, Outcome::kReproduced)
      << find(rows, "[3] exponent").ours;
  EXPECT_EQ(find(claim3_rows(fig3_data(0.0)), "[3] jump of G").verdict.outcome, Outcome::kDeviates);
  ReportData no_phic = fig3_data(0.1);
  no_phic.fig3_phic.clear();
  EXPECT_EQ(find(claim3_rows(no_phic), "[3] jump of G").verdict.outcome, Outcome::kNotResolved);
}

TEST(Claims, Claim5TrendsOfG0Z0AndPhic) {
  ReportData d;
  G0Dz g;
  g.key = key(3);
  const double mus[] = {0.01, 0.1, 0.5, 1.0};
  for (double mu : mus) {
    G0Row r;
    r.mu = mu, r.z0 = 3.8 - 0.1 * std::log10(mu / 0.01), r.g0 = 0.1 * (r.z0 - 3.0), r.g0_error = 0.002;
    r.a = 0.5, r.a_error = 0.02, r.converged = r.in_line = true;
    g.per_mu.push_back(r);
  }
  g.slope = 0.1, g.slope_error = 0.001, g.r_squared = 0.999, g.r_squared_centered = 0.99, g.n = 4;
  d.g0 = g;
  for (double mu : mus)
    for (int s = 0; s < 2; ++s)
      d.s5.push_back({key(s), sample_name(s), mu, 0.842 - 0.004 * std::log10(mu / 0.01) + 0.0005 * s,
                      3.8 - 0.1 * std::log10(mu / 0.01) + 0.01 * s, 1000});
  const auto rows = claim5_rows(d);
  EXPECT_EQ(find(rows, "[5] G0(mu) > 0").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[5] G0 falls").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[5] G0 ∝").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[5] Z0 falls").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(rows, "[5] phi_c falls").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(phic_rows(d), "[3,5] phi_c(mu = 0.01)").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(exponent_rows(d), "[7] a ~ 1/2").verdict.outcome, Outcome::kReproduced);
  EXPECT_EQ(find(exponent_rows(d), "[7] exponent a").verdict.outcome, Outcome::kReproduced);
  // phi_c rising with mu deviates; the line over two mu is not resolved.
  for (auto& f : d.s5) f.phi_c = 0.84 + 0.01 * f.mu;
  d.g0->n = 2;
  const auto bad = claim5_rows(d);
  EXPECT_EQ(find(bad, "[5] phi_c falls").verdict.outcome, Outcome::kDeviates);
  EXPECT_EQ(find(bad, "[5] G0 ∝").verdict.outcome, Outcome::kNotResolved);
}

TEST(Claims, Claim6LossModulusProportionalToOmegaAndGFlat) {
  ReportData d;
  for (double omega : {1e-4, 1e-3, 3e-3, 1e-2, 1e-1}) {
    d.s1.push_back(shear(1.0, 0.87, 1e-7, omega < 1e-2 ? 1.0 + 0.01 * std::log10(omega) : 1.5, "s",
                         omega, 2.0 * omega * (1.0 + 0.01 * std::sin(omega * 1e3))));
  }
  const auto rows = claim6_rows(d);
  EXPECT_EQ(find(rows, "[6] slope").verdict.outcome, Outcome::kReproduced) << find(rows, "[6] slope").ours;
  EXPECT_EQ(find(rows, "[6] spread").verdict.outcome, Outcome::kReproduced);
  for (auto& s : d.s1) s.g_loss = std::pow(s.omega, 0.5);
  d.s1[0].g = 3.0;
  const auto bad = claim6_rows(d);
  EXPECT_EQ(find(bad, "[6] slope").verdict.outcome, Outcome::kDeviates);
  EXPECT_EQ(find(bad, "[6] spread").verdict.outcome, Outcome::kDeviates);
}

TEST(Claims, ProtocolTableGroupsByMuAndTRelax) {
  ReportData d;
  d.s5 = {{key(1), "a", 1.0, 0.8395, 3.2, 1000}, {key(2), "b", 1.0, 0.8405, 3.3, 1000}};
  d.trelax = {{key(3), "c", 1.0, 0.814, 3.0, 50}, {key(4), "d", 1.0, 0.815, 3.1, 50}};
  const auto rows = protocol_rows(d);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].t_relax_min, 50.0);
  EXPECT_NEAR(rows[1].phi_c, 0.84, 1e-12);
  EXPECT_NE(protocol_sentence(rows).find("depend on the relaxation protocol"), std::string::npos);
  EXPECT_NE(protocol_sentence(protocol_rows(ReportData{})).find("not run"), std::string::npos);
  d.trelax.pop_back();  // one sample at t_relax_min = 50: its spread is unknown
  EXPECT_NE(protocol_sentence(protocol_rows(d)).find("not resolved"), std::string::npos);
}

TEST(Claims, EveryClaimHasARowWhenNothingWasRun) {
  const auto rows = all_claims(ReportData{});
  for (const char* q : {"[1]", "[2]", "[3]", "[4]", "[5]", "[6]", "[7]"})
    EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [&](const ClaimRow& r) { return r.quantity.rfind(q, 0) == 0; }))
        << q;
  for (const auto& r : rows) EXPECT_EQ(r.verdict.outcome, Outcome::kNotResolved) << r.quantity;
}

}  // namespace
}  // namespace fj::report
