// fit_scaling and fit_g0_dz on synthetic shear and find_phic artifacts written with the store API:
// G follows the paper's scaling function F(x) (or G_lin = G0 + A dphi^a), so the stages must
// give back the parameters the data were made with.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "StageTestUtil.h"
#include "analysis/ScalingFit.h"
#include "params/Params.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"
#include "store/Sha256.h"
#include "store/StageRun.h"

namespace fj::stages::test {
namespace {

// A shear artifact as the shear stage writes it, as far as the fit stages read it.
std::string write_shear(const fs::path& root, const std::string& sample, double mu, double phi,
                        double gamma0, double g) {
  YAML::Node p;
  p["shear"]["omega"] = params::real_value(1e-4);
  p["shear"]["cycles"] = 2;
  p["shear"]["phi"] = params::real_value(phi);
  p["shear"]["gamma0"] = params::real_value(gamma0);
  store::StageRun run(root, "shear", 1, p, {sample});
  store::Content c;
  pipeline::put_shear_moduli(c, {g, 0.0, mu, phi, gamma0});
  run.finish(c);
  return run.output_path().string();
}

std::string write_phic(const fs::path& root, const std::string& sample, double mu, double phi_c,
                       double z0) {
  YAML::Node p;
  p["find_phic"]["gamma0"] = params::real_value(1e-7);
  store::StageRun run(root, "find_phic", 1, p, {sample});
  store::Content c;
  pipeline::PhicResult s;
  s.phi_c = phi_c;
  s.z0 = z0;
  s.z0_raw = z0 + 0.1;
  s.mu = mu;
  s.found = true;
  pipeline::put_phic(c, s);
  run.finish(c);
  return run.output_path().string();
}

std::string sample_key(const std::string& name) {
  return store::Sha256::of("compress " + name);
}

std::vector<std::string> with_inputs(std::vector<std::string> args,
                                     const std::vector<std::string>& in,
                                     const std::vector<std::string>& phic) {
  args.push_back("--in");
  args.insert(args.end(), in.begin(), in.end());
  args.push_back("--phic");
  args.insert(args.end(), phic.begin(), phic.end());
  return args;
}

// The paper's values (SPEC §4).
constexpr analysis::ScalingParams kTrue{1.00, 0.90, -1.13, 1.13};
const std::vector<double> kAmplitudes = {1e-7, 2e-7, 5e-7, 1e-6, 3e-6, 1e-5, 3e-5,
                                         1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1};

double g_lin_of(double dphi) {
  return 0.3 + 2.0 * std::sqrt(dphi);
}

double g_scaling(double mu, double dphi, double gamma0) {
  const double x = analysis::scaling_variable({mu, dphi, gamma0}, kTrue);
  return g_lin_of(dphi) * analysis::scaling_function(x, kTrue.a0, kTrue.a1);
}

TEST(FitScalingStage, RecoversTheScalingLawAndExcludesTheSecondPlateau) {
  TempDir dir;
  const fs::path root = dir.root();
  std::vector<std::string> shears, phic;
  // Three mu on the F branch only, one sample each (phi_c = 0.84).
  for (double mu : {0.01, 0.03, 0.1}) {
    const std::string s = sample_key("mu " + std::to_string(mu));
    phic.push_back(write_phic(root, s, mu, 0.84, 3.5));
    for (double dphi : {1e-3, 3e-3, 1e-2})
      for (double g0 : kAmplitudes)
        shears.push_back(write_shear(root, s, mu, 0.84 + dphi, g0, g_scaling(mu, dphi, g0)));
  }
  // mu = 1e-3 at one phi, with a second plateau: where F would take G below 1.1 G_fl, G is the
  // frictionless G_fl (given by mu = 0 shears at the same phi and gamma0).
  const double mu_p = 1e-3, phic_p = 0.8405, dphi_p = 1e-2, g_fl = 0.25 * g_lin_of(dphi_p);
  const std::string sp = sample_key("plateau"), s0 = sample_key("frictionless");
  phic.push_back(write_phic(root, sp, mu_p, phic_p, 3.6));
  std::size_t injected = 0;
  for (double g0 : kAmplitudes) {
    double g = g_scaling(mu_p, dphi_p, g0);
    if (g < 1.1 * g_fl) {
      g = g_fl;
      ++injected;
    }
    shears.push_back(write_shear(root, sp, mu_p, phic_p + dphi_p, g0, g));
    shears.push_back(write_shear(root, s0, 0.0, phic_p + dphi_p, g0, g_fl));
  }
  ASSERT_GE(injected, 3u);

  const RunResult r = stage(FJ_FIT_SCALING_EXE, root, with_inputs({}, shears, phic));
  ASSERT_EQ(r.rc, 0) << r.err;
  const store::Artifact a = store::read_artifact(r.path());
  EXPECT_EQ(a.provenance.stage, "fit_scaling");
  const pipeline::ScalingOutput fit = pipeline::scaling_output(a);
  EXPECT_TRUE(fit.converged);
  // Noise-free data, so the only error is G_lin's: the line through the three smallest
  // amplitudes overestimates G_lin by up to ~3.5e-4 relative where x(1e-7) ~ 5e-3
  // (docs/analysis.md; checked below), which moves b1, b2, c by ~1e-4 and A0 by ~6e-4 here.
  EXPECT_NEAR(fit.b1.value, kTrue.b1, 1e-3);
  EXPECT_NEAR(fit.b2.value, kTrue.b2, 1e-3);
  EXPECT_NEAR(fit.a1.value, kTrue.a1, 1e-3);
  EXPECT_EQ(fit.c.value, fit.a1.value);
  EXPECT_NEAR(fit.a0.value, kTrue.a0, 5e-3);
  EXPECT_GT(fit.b1.error, 0.0);

  // G_lin of each of the 10 mu > 0 states (plus the mu = 0 one), against the truth.
  const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
  ASSERT_EQ(gl.rows.size(), 11u);
  for (std::size_t k = 0; k < gl.rows.size(); ++k) {
    const pipeline::GLinRow& row = gl.rows[k];
    if (row.mu == 0.0) continue;
    EXPECT_EQ(row.phi_c_own, 1.0);
    const double truth = g_lin_of(row.dphi);
    EXPECT_NEAR(row.g_lin / truth, 1.0, 1e-3) << "state " << k;
    EXPECT_GE(row.g_lin, truth);  // the line's bias is upward on F's concave start
  }

  // Points: every mu > 0 shear; exactly the injected plateau points are excluded, as such.
  ASSERT_EQ(fit.rows.size(), 10 * kAmplitudes.size());
  std::size_t excluded = 0;
  for (std::size_t k = 0; k < fit.rows.size(); ++k) {
    const pipeline::ScalingRow& p = fit.rows[k];
    const bool plateau = p.mu == mu_p && p.g == g_fl;
    EXPECT_EQ(p.reason, plateau ? pipeline::ScalingReason::kSecondPlateau
                                : pipeline::ScalingReason::kUsed)
        << "point " << k;
    EXPECT_EQ(p.used, plateau ? 0.0 : 1.0);
    if (p.mu == mu_p) {
      EXPECT_EQ(p.g_frictionless, g_fl);
    } else {
      EXPECT_TRUE(std::isnan(p.g_frictionless));
    }
    if (!plateau) {
      EXPECT_NEAR(p.g_over_g_lin / p.f, 1.0, 1e-3);
    }
    excluded += plateau;
  }
  EXPECT_EQ(excluded, injected);
  EXPECT_EQ(fit.second_plateau, static_cast<double>(injected));

  // The key does not depend on the order (or repetition) of the inputs.
  std::vector<std::string> shuffled = shears;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  shuffled.push_back(shears.front());
  std::vector<std::string> phic_rev(phic.rbegin(), phic.rend());
  const RunResult again = stage(FJ_FIT_SCALING_EXE, root, with_inputs({}, shuffled, phic_rev));
  ASSERT_EQ(again.rc, 0) << again.err;
  EXPECT_EQ(again.path(), r.path());
  EXPECT_EQ(store::read_artifact(again.path()).provenance.content_hash, a.provenance.content_hash);

  // Bad input, exit 2: a find_phic artifact where shears are expected; a mu without phi_c.
  const RunResult wrong = stage(FJ_FIT_SCALING_EXE, root, with_inputs({}, {phic[0]}, phic));
  EXPECT_EQ(wrong.rc, 2);
  EXPECT_NE(wrong.err.find("is a find_phic artifact"), std::string::npos) << wrong.err;
  const RunResult no_phic =
      stage(FJ_FIT_SCALING_EXE, root, with_inputs({}, shears, {phic.begin(), phic.end() - 1}));
  EXPECT_EQ(no_phic.rc, 2);
  EXPECT_NE(no_phic.err.find("no find_phic artifact with mu = 0.001"), std::string::npos)
      << no_phic.err;
}

TEST(FitG0DzStage, RecoversG0AndExponentPerMuAndTheirLineInDZ) {
  TempDir dir;
  const fs::path root = dir.root();
  const double slope = 0.05, amplitude = 0.6, exponent = 0.52;
  const std::vector<double> dphis = {1e-4, 2e-4, 5e-4, 1e-3, 1e-2};
  // G is exactly linear in gamma0, so that the extrapolated G_lin is exact.
  auto sweep = [&](std::vector<std::string>& out, const std::string& s, double mu, double phi_c,
                   double g0) {
    for (double dphi : dphis) {
      const double g_lin = g0 + amplitude * std::pow(dphi, exponent);
      for (double gamma0 : {1e-7, 2e-7, 5e-7})
        out.push_back(
            write_shear(root, s, mu, phi_c + dphi, gamma0, g_lin * (1.0 - 50.0 * gamma0)));
    }
  };
  std::vector<std::string> shears, phic;
  // mu = 0.01: two samples with their own phi_c; Z0 is their mean, 3.8.
  const double g0_a = slope * (3.8 - 3.0), g0_b = slope * (3.4 - 3.0), g0_c = slope * (3.15 - 3.0);
  phic.push_back(write_phic(root, sample_key("a1"), 0.01, 0.8400, 3.75));
  phic.push_back(write_phic(root, sample_key("a2"), 0.01, 0.8410, 3.85));
  sweep(shears, sample_key("a1"), 0.01, 0.8400, g0_a);
  sweep(shears, sample_key("a2"), 0.01, 0.8410, g0_a);
  // mu = 0.1: one sample with find_phic, one without (it takes the mean phi_c of this mu).
  phic.push_back(write_phic(root, sample_key("b1"), 0.1, 0.8350, 3.4));
  sweep(shears, sample_key("b1"), 0.1, 0.8350, g0_b);
  sweep(shears, sample_key("b2"), 0.1, 0.8350, g0_b);
  phic.push_back(write_phic(root, sample_key("c1"), 1.0, 0.8300, 3.15));
  sweep(shears, sample_key("c1"), 1.0, 0.8300, g0_c);

  const RunResult r = stage(FJ_FIT_G0_DZ_EXE, root, with_inputs({}, shears, phic));
  ASSERT_EQ(r.rc, 0) << r.err;
  const store::Artifact a = store::read_artifact(r.path());
  EXPECT_EQ(a.provenance.stage, "fit_g0_dz");
  const pipeline::G0Output out = pipeline::g0_output(a);
  ASSERT_EQ(out.per_mu.size(), 3u);
  const std::map<double, std::pair<double, double>> truth = {
      {0.01, {g0_a, 3.8}}, {0.1, {g0_b, 3.4}}, {1.0, {g0_c, 3.15}}};
  for (const pipeline::G0MuRow& row : out.per_mu) {
    const double mu = row.mu;
    ASSERT_TRUE(truth.count(mu)) << mu;
    EXPECT_EQ(row.states, mu == 1.0 ? 5.0 : 10.0);
    EXPECT_EQ(row.converged, 1.0);
    EXPECT_EQ(row.in_line, 1.0);
    EXPECT_NEAR(row.z0, truth.at(mu).second, 1e-12);
    EXPECT_EQ(row.z_iso, 3.0);
    EXPECT_NEAR(row.g0, truth.at(mu).first, 1e-6 * truth.at(mu).first);
    EXPECT_NEAR(row.amplitude, amplitude, 1e-6);
    EXPECT_NEAR(row.a, exponent, 1e-6);
  }
  EXPECT_NEAR(out.line.slope, slope, 1e-6 * slope);
  EXPECT_NEAR(out.line.intercept, 0.0, 1e-6 * slope) << "G0 built proportional: the line's intercept is 0";
  EXPECT_NEAR(out.line.r_squared, 1.0, 1e-9);
  EXPECT_EQ(out.line.n, 3u);

  // The sample without find_phic is marked as using the mean phi_c.
  const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
  for (const pipeline::GLinRow& row : gl.rows) {
    const std::string& s = gl.samples.at(static_cast<std::size_t>(row.sample));
    EXPECT_EQ(row.phi_c_own, s == sample_key("b2") ? 0.0 : 1.0);
    EXPECT_EQ(row.used, 1.0);
  }

  // One mu only: its G0 fit, and no line (NaN, with a warning).
  const std::vector<std::string> one_mu(shears.end() - 15, shears.end());
  const RunResult one = stage(FJ_FIT_G0_DZ_EXE, root, with_inputs({}, one_mu, phic));
  ASSERT_EQ(one.rc, 0) << one.err;
  const store::Artifact b = store::read_artifact(one.path());
  const pipeline::G0Output one_out = pipeline::g0_output(b);
  EXPECT_EQ(one_out.per_mu.size(), 1u);
  EXPECT_TRUE(std::isnan(one_out.line.slope));
  EXPECT_NE(one.err.find("needs 2 with different Z0: stored as NaN"), std::string::npos) << one.err;

  // Too few states for any G0 fit: bad input, exit 2.
  const std::vector<std::string> few_states(shears.end() - 3, shears.end());
  const RunResult few = stage(FJ_FIT_G0_DZ_EXE, root, with_inputs({}, few_states, phic));
  EXPECT_EQ(few.rc, 2);
  EXPECT_NE(few.err.find("needs a value of mu > 0 with at least 4 states"), std::string::npos)
      << few.err;
}

}  // namespace
}  // namespace fj::stages::test
