// find_phic run by hand on the smoke preset: generate -> compress -> find_phic through the
// executables in a temporary folder; the artifact's content against the compress artifact and
// the shear stage; determinism; exit codes 2 (bad input) and 1 (nothing jams).

#include <algorithm>
#include <set>

#include "StageTestUtil.h"
#include "store/Artifact.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::stages::test {
namespace {

double scalar(const store::Artifact& a, const std::string& name) {
  return store::get_fit(a.content, "fit/scalars").at(name).value;
}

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
  const store::Table index = store::get_table(compress.content, "states/index");
  const auto& grid = index.column("phi");
  const double phi_c = scalar(a, "phi_c");
  const auto k = static_cast<std::size_t>(scalar(a, "index"));
  ASSERT_LT(k, grid.size());
  EXPECT_EQ(grid[k], phi_c);
  EXPECT_EQ(scalar(a, "Z0"), index.column("z")[k]);
  EXPECT_EQ(scalar(a, "Z0_raw"), index.column("z_raw")[k]);
  EXPECT_GT(scalar(a, "Z0"), 0.0);
  EXPECT_EQ(scalar(a, "mu"), 0.01);
  EXPECT_EQ(scalar(a, "found"), 1.0);
  EXPECT_EQ(scalar(a, "at_grid_start"), 0.0);  // the smoke grid starts at phi_I = 0.75

  // The trials: grid points, none twice, unjammed below phi_c and jammed at it; coarse first.
  const double g_th = scalar(a, "G_th");
  const store::Table trials = store::get_table(a.content, "trials");
  ASSERT_EQ(trials.rows(), static_cast<std::size_t>(scalar(a, "shears")));
  std::set<double> seen;
  bool saw_phi_c = false;
  for (std::size_t r = 0; r < trials.rows(); ++r) {
    const auto i = static_cast<std::size_t>(trials.column("index")[r]);
    const double phi = trials.column("phi")[r], g = trials.column("G")[r];
    ASSERT_LT(i, grid.size());
    EXPECT_EQ(grid[i], phi);
    EXPECT_EQ(trials.column("z")[r], index.column("z")[i]);
    EXPECT_TRUE(seen.insert(phi).second) << "phi " << phi << " tried twice";
    if (phi < phi_c) {
      EXPECT_LE(g, g_th) << "phi " << phi << " below phi_c is jammed";
    }
    if (phi == phi_c) {
      EXPECT_GT(g, g_th);
      saw_phi_c = true;
    }
  }
  EXPECT_TRUE(saw_phi_c);
  EXPECT_EQ(trials.column("phase")[0], 0.0);

  // The in-process G is the shear stage's G for the same state and amplitude, bit for bit.
  const auto at_phi_c = std::find(trials.column("phi").begin(), trials.column("phi").end(), phi_c);
  const double g_phi_c = trials.column("G")[at_phi_c - trials.column("phi").begin()];
  char phi_text[32];
  std::snprintf(phi_text, sizeof phi_text, "%.17g", phi_c);
  const RunResult sh =
      stage(FJ_SHEAR_EXE, root, {"--in", comp.path(), "--phi", phi_text, "--gamma0", "1e-4"});
  ASSERT_EQ(sh.rc, 0) << sh.err;
  ASSERT_EQ(scalar(a, "gamma0"), 1e-4);  // the smoke preset's find_phic.gamma0
  EXPECT_EQ(store::get_fit(store::read_artifact(sh.path()).content, "results/moduli").at("G").value,
            g_phi_c);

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
