// The whole chain by hand on the smoke preset, through the executables: generate -> compress
// (mu = 0.01, 0.1) -> find_phic -> shear at phi_c + dphi for several gamma0 -> fit_scaling and
// fit_g0_dz. 64 disks give no physics worth fitting; this checks that real artifacts flow
// through every stage, that the fits read them correctly, and that the store stays consistent.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "StageTestUtil.h"
#include "pipeline/CompressArtifact.h"
#include "pipeline/G0Artifact.h"
#include "pipeline/PhicArtifact.h"
#include "pipeline/ScalingArtifact.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

TEST(SmokeChain, GenerateCompressFindPhicShearAndBothFits) {
  TempDir dir;
  const fs::path root = dir.root();
  const RunResult gen = stage(FJ_GENERATE_EXE, root, {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  std::vector<std::string> shears, phic;
  std::size_t expected_states = 0;
  for (const char* mu : {"0.01", "0.1"}) {
    const RunResult comp = stage(FJ_COMPRESS_EXE, root, {"--in", gen.path(), "--mu", mu});
    ASSERT_EQ(comp.rc, 0) << comp.err;
    const RunResult fp = stage(FJ_FIND_PHIC_EXE, root, {"--in", comp.path()});
    ASSERT_EQ(fp.rc, 0) << fp.err;
    phic.push_back(fp.path());
    const double phi_c = pipeline::phic_input(store::read_artifact(fp.path())).phi_c;
    // Four states at phi_c + 0.002 * 2^k, a geometric ladder like the paper's phi - phi_c.
    const auto grid = pipeline::compress_input(store::read_artifact(comp.path())).phis();
    std::size_t states = 0;
    for (double dphi : {0.002, 0.004, 0.008, 0.016}) {
      const auto it = std::find_if(grid.begin(), grid.end(), [&](double phi) {
        return std::fabs(phi - phi_c - dphi) < 1e-9;
      });
      if (it == grid.end()) continue;
      ++states;
      char phi_text[32];
      std::snprintf(phi_text, sizeof phi_text, "%.17g", *it);
      for (const char* gamma0 : {"1e-7", "2e-7", "5e-7", "1e-4"}) {
        const RunResult sh =
            stage(FJ_SHEAR_EXE, root, {"--in", comp.path(), "--phi", phi_text, "--gamma0", gamma0});
        ASSERT_EQ(sh.rc, 0) << sh.err;
        shears.push_back(sh.path());
      }
    }
    ASSERT_EQ(states, 4u) << "mu = " << mu << ": phi_c = " << phi_c << " leaves too few states";
    expected_states += states;
  }

  std::vector<std::string> args = {"--in"};
  args.insert(args.end(), shears.begin(), shears.end());
  args.push_back("--phic");
  args.insert(args.end(), phic.begin(), phic.end());

  const RunResult fs_run = stage(FJ_FIT_SCALING_EXE, root, args);
  ASSERT_EQ(fs_run.rc, 0) << fs_run.err;
  const store::Artifact scaling = store::read_artifact(fs_run.path());
  EXPECT_EQ(scaling.provenance.input_keys.size(), shears.size() + phic.size());
  const pipeline::ScalingOutput fit = pipeline::scaling_output(scaling);
  EXPECT_EQ(fit.rows.size(), shears.size());
  for (const auto& p : fit.rows) EXPECT_GT(p.dphi, 0.0);
  for (double v : {fit.b1.value, fit.b2.value, fit.a0.value, fit.a1.value, fit.chi2})
    EXPECT_TRUE(std::isfinite(v));

  // 64 disks give a G_lin(phi) that is mostly noise, and G0 + A dphi^a may not converge on it
  // (it does not for seed 1: the fit runs to a -> 0). The stage still stores its artifact (the
  // pipeline's figures and report say "not resolved"): the line is NaN exactly when fewer than
  // two mu > 0 converged, and the warning says so.
  const RunResult g0_run = stage(FJ_FIT_G0_DZ_EXE, root, args);
  ASSERT_EQ(g0_run.rc, 0) << g0_run.err;
  const store::Artifact g0 = store::read_artifact(g0_run.path());
  const pipeline::G0Output out = pipeline::g0_output(g0);
  ASSERT_EQ(out.per_mu.size(), 2u);
  EXPECT_EQ(out.per_mu[0].states + out.per_mu[1].states, static_cast<double>(expected_states));
  double in_line = 0.0;
  for (const auto& r : out.per_mu) in_line += r.in_line;
  const double slope = out.line.slope;
  EXPECT_EQ(std::isfinite(slope), in_line >= 2.0) << g0_run.err;
  if (in_line < 2.0) {
    EXPECT_NE(g0_run.err.find("needs 2: stored as NaN"), std::string::npos) << g0_run.err;
  }

  const RunResult audit = run(FJ_AUDIT_EXE, {"--all", "--root", root.string()}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out << audit.err;
}

}  // namespace
}  // namespace fj::stages::test
