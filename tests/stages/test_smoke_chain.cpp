// The whole chain by hand on the smoke preset, through the executables: generate -> compress
// (mu = 0.01, 0.1) -> find_phic -> shear at phi_c + dphi for several gamma0 -> fit_scaling and
// fit_g0_dz. 64 disks give no physics worth fitting; this checks that real artifacts flow
// through every stage, that the fits read them correctly, and that the store stays consistent.
// And it pins the numbers: every artifact's content hash, by key, is in smoke-chain.pinned, so a
// change of any stage's numbers under an unchanged key fails here (issue 23: a change of numbers
// needs a version bump). The hashes are bitwise the same on any CPU (-ffp-contract=off, results
// independent of threads and of -march).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "StageTestUtil.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

// Every artifact of the store against the pinned table ("stage key content_hash" per line).
// FJ_PIN_WRITE=<file> writes the table this run made, to pin a change that was meant.
void expect_pinned_numbers(const fs::path& root) {
  std::map<std::string, std::pair<std::string, std::string>> made;  // key -> stage, hash
  for (const auto& folder : fs::directory_iterator(root / "store"))
    for (const auto& file : fs::directory_iterator(folder.path())) {
      const store::Artifact a = store::read_artifact(file.path());
      made[a.provenance.key] = {a.provenance.stage, a.provenance.content_hash};
    }
  std::ostringstream table;
  for (const auto& [key, sh] : made) table << sh.first << " " << key << " " << sh.second << "\n";
  if (const char* out = std::getenv("FJ_PIN_WRITE")) std::ofstream(out) << table.str();
  std::map<std::string, std::pair<std::string, std::string>> pinned;
  std::ifstream in(std::string(FJ_SOURCE_DIR) + "/tests/stages/smoke-chain.pinned");
  ASSERT_TRUE(in) << "tests/stages/smoke-chain.pinned is missing";
  for (std::string stage, key, hash; in >> stage >> key >> hash;) pinned[key] = {stage, hash};
  for (const auto& [key, sh] : made) {
    const auto it = pinned.find(key);
    if (it == pinned.end()) {
      ADD_FAILURE() << sh.first << " made key " << key << ", which is not pinned: a key changes "
                    << "with a stage's params, inputs or algorithm version; if that was meant, "
                    << "pin it (FJ_PIN_WRITE=<file>, then copy the file over "
                    << "tests/stages/smoke-chain.pinned)";
    } else if (it->second.second != sh.second) {
      ADD_FAILURE() << "stage " << sh.first << "'s numbers changed under key " << key
                    << " (content hash " << sh.second << ", pinned " << it->second.second
                    << "): bump its algorithm version in src/pipeline/cli/StageKeys.cpp (and say why "
                    << "in the commit), then pin the new key";
    }
  }
  for (const auto& [key, sh] : pinned)
    if (!made.count(key))
      ADD_FAILURE() << "pinned " << sh.first << " key " << key << " was not made: its key "
                    << "changed; pin the new one and drop this line";
  EXPECT_EQ(made.size(), pinned.size());
}

// Every artifact the stages wrote says its layout, and every real number in it its unit (on its
// dataset, or a fit value's on its group): docs/store.md, "Layout of an artifact".
void expect_layouts_and_units(const fs::path& root) {
  std::size_t artifacts = 0;
  for (const auto& folder : fs::directory_iterator(root / "store"))
    for (const auto& file : fs::directory_iterator(folder.path())) {
      const store::Artifact a = store::read_artifact(file.path());
      ++artifacts;
      EXPECT_EQ(a.content.layout().rfind(a.provenance.stage + " ", 0), 0u)
          << file.path() << ": layout '" << a.content.layout() << "'";
      const auto unit = [&](const std::string& path) { return a.content.attribute(path, "unit"); };
      for (const auto& [path, ds] : a.content.datasets()) {
        if (!std::holds_alternative<std::vector<double>>(ds.data)) continue;
        const std::string parent = path.substr(0, path.rfind('/'));
        const bool fit_value = path.ends_with("/value") || path.ends_with("/error");
        EXPECT_TRUE(unit(path) || (fit_value && unit(parent)))
            << a.provenance.stage << " artifact " << file.path().filename() << ": " << path
            << " has no unit";
      }
    }
  EXPECT_GT(artifacts, 10u);
}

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
    EXPECT_NE(g0_run.err.find("needs 2 with different Z0: stored as NaN"), std::string::npos) << g0_run.err;
  }

  // The static path too: every state's stiffness matrix, and phi_c from it.
  const std::string compress01 = store::read_artifact(phic[0]).provenance.input_keys[0];
  const RunResult lin = stage(FJ_LINEAR_EXE, root, {"--in", compress01});
  ASSERT_EQ(lin.rc, 0) << lin.err;
  const RunResult fp_static = stage(FJ_FIND_PHIC_EXE, root,
                                    {"--in", compress01, "--linear", lin.path(), "--set",
                                     "find_phic.method=static"});
  ASSERT_EQ(fp_static.rc, 0) << fp_static.err;

  const RunResult audit = run(FJ_AUDIT_EXE, {"--all", "--root", root.string()}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out << audit.err;
  expect_layouts_and_units(root);
  expect_pinned_numbers(root);
}

}  // namespace
}  // namespace fj::stages::test
