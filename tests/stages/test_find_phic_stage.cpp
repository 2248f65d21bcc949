// find_phic run by hand on the smoke preset: generate -> compress -> find_phic through the
// executables in a temporary folder; the artifact's content against the compress artifact and
// the shear stage; determinism; exit codes 2 (bad input) and 1 (nothing jams).

#include <algorithm>
#include <set>

#include "StageTestUtil.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

TEST(FindPhicStage, SmokeScanDeterminismAndExitCodes) {
  TempDir dir;
  const fs::path root = dir.root();
  const RunResult gen = stage(FJ_GENERATE_EXE, root, {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const RunResult comp = stage(FJ_COMPRESS_EXE, root, {"--in", gen.path(), "--mu", "0.01"});
  ASSERT_EQ(comp.rc, 0) << comp.err;
  const store::Artifact compress = store::read_artifact(comp.path());

  const RunResult fp = stage(FJ_FIND_PHIC_EXE, root, {"--in", comp.path()});
  ASSERT_EQ(fp.rc, 0) << fp.err;
  const store::Artifact a = store::read_artifact(fp.path());
  EXPECT_EQ(a.provenance.stage, "find_phic");
  EXPECT_EQ(a.provenance.input_keys, std::vector<std::string>{compress.provenance.key});

  // phi_c is a saved phi; Z0 is the index table's Z there.
  const std::vector<pipeline::CompressRow> index = pipeline::compress_input(compress).index;
  const pipeline::PhicResult result = pipeline::phic_result(a);
  const double phi_c = result.phi_c;
  const std::size_t k = result.index;
  ASSERT_LT(k, index.size());
  EXPECT_EQ(index[k].phi, phi_c);
  EXPECT_EQ(result.z0, index[k].z);
  EXPECT_EQ(result.z0_raw, index[k].z_raw);
  EXPECT_EQ(result.pressure, index[k].pressure);
  EXPECT_GT(result.z0, 0.0);
  EXPECT_EQ(result.mu, 0.01);
  EXPECT_TRUE(result.found);
  EXPECT_FALSE(result.at_grid_start);  // the smoke grid starts at phi_I = 0.75
  EXPECT_FALSE(result.by_static);

  // The trials: grid points, none twice, unjammed below phi_c and jammed at it; coarse first.
  const double g_th = result.g_th;
  const std::vector<pipeline::PhicTrial>& trials = result.trials;
  ASSERT_EQ(trials.size(), result.shears);
  std::set<double> seen;
  bool saw_phi_c = false;
  double g_phi_c = 0.0;
  for (const pipeline::PhicTrial& t : trials) {
    const std::size_t i = t.index;
    const double phi = t.phi, g = t.g;
    ASSERT_LT(i, index.size());
    EXPECT_EQ(index[i].phi, phi);
    EXPECT_EQ(t.z, index[i].z);
    EXPECT_TRUE(seen.insert(phi).second) << "phi " << phi << " tried twice";
    if (phi < phi_c) {
      EXPECT_LE(g, g_th) << "phi " << phi << " below phi_c is jammed";
    }
    if (phi == phi_c) {
      EXPECT_GT(g, g_th);
      saw_phi_c = true;
      g_phi_c = g;
    }
  }
  EXPECT_TRUE(saw_phi_c);
  EXPECT_EQ(trials[0].phase, pipeline::PhicPhase::kCoarse);

  // The in-process G is the shear stage's G for the same state and amplitude, bit for bit.
  char phi_text[32];
  std::snprintf(phi_text, sizeof phi_text, "%.17g", phi_c);
  const RunResult sh =
      stage(FJ_SHEAR_EXE, root, {"--in", comp.path(), "--phi", phi_text, "--gamma0", "1e-4"});
  ASSERT_EQ(sh.rc, 0) << sh.err;
  ASSERT_EQ(result.gamma0, 1e-4);  // the smoke preset's find_phic.gamma0
  EXPECT_EQ(pipeline::shear_input(store::read_artifact(sh.path())).g, g_phi_c);

  // Determinism: the same command gives the same key and content.
  const RunResult again = stage(FJ_FIND_PHIC_EXE, root, {"--in", compress.provenance.key});
  ASSERT_EQ(again.rc, 0) << again.err;
  EXPECT_EQ(again.path(), fp.path());
  EXPECT_EQ(store::read_artifact(again.path()).provenance.content_hash, a.provenance.content_hash);

  // Bad input: exit 2 and nothing logged.
  const fs::path log = root / "events.jsonl";
  const std::size_t events = read_lines(log).size();
  const RunResult wrong = stage(FJ_FIND_PHIC_EXE, root, {"--in", gen.path()});
  EXPECT_EQ(wrong.rc, 2);
  EXPECT_NE(wrong.err.find("must be a compress artifact, not generate"), std::string::npos)
      << wrong.err;
  const RunResult bad_set =
      stage(FJ_FIND_PHIC_EXE, root, {"--in", comp.path(), "--set", "find_phic.G_th=-1"});
  EXPECT_EQ(bad_set.rc, 2);
  EXPECT_NE(bad_set.err.find("find_phic.G_th"), std::string::npos) << bad_set.err;
  const RunResult missing = stage(FJ_FIND_PHIC_EXE, root, {"--in", std::string(64, 'a')});
  EXPECT_EQ(missing.rc, 2);
  EXPECT_EQ(read_lines(log).size(), events);

  // Nothing jams: exit 1, the message names the largest G, and a `failed` event.
  const RunResult none =
      stage(FJ_FIND_PHIC_EXE, root, {"--in", comp.path(), "--set", "find_phic.G_th=100"});
  EXPECT_EQ(none.rc, 1);
  EXPECT_NE(none.err.find("the largest G found is"), std::string::npos) << none.err;
  const auto lines = read_lines(log);
  ASSERT_EQ(lines.size(), events + 2);
  EXPECT_NE(lines.back().find("\"type\":\"failed\""), std::string::npos) << lines.back();

  // The store and the log are consistent.
  const RunResult audit = run(FJ_AUDIT_EXE, {"--all", "--root", root.string()}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out << audit.err;
}

}  // namespace
}  // namespace fj::stages::test
