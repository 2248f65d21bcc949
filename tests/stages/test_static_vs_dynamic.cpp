// Issue 10, test 4: the static modulus against the dynamics, on the quick preset's own states
// (N = 500, seed 1; the compression stops at phi = 0.87, where quick's save grid has a state).
// SPEC §7: at phi = 0.87 the engine's dynamic G of the last cycle at gamma0 = 1e-6 equals the
// static G of the same saved state to 1e-5 relative for mu = 0.01 (its sliding contacts taken
// as sliding), and to 0.3% for mu = 0 (the rattlers, left out of K, carry a little stress).
// The numbers near phi_c, where the two must not agree, are in docs/linear.md.

#include <cmath>
#include <cstdio>

#include "StageTestUtil.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

RunResult quick(const std::string& exe, const fs::path& root, std::vector<std::string> args) {
  args.insert(args.begin(), {"--params", FJ_QUICK_PARAMS, "--root", root.string(), "--threads",
                             "2", "--set", "compress.phi_max=0.87"});
  return run(exe, args, root.parent_path());
}

TEST(StaticVsDynamic, QuickStatesAtPhi087AgreeAsSpec7Says) {
  TempDir dir;
  const fs::path root = dir.root();
  const RunResult gen = quick(FJ_GENERATE_EXE, root, {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  for (const auto& [mu, tolerance] : {std::pair{"0.01", 1e-5}, std::pair{"0", 3e-3}}) {
    const RunResult comp = quick(FJ_COMPRESS_EXE, root, {"--in", gen.path(), "--mu", mu});
    ASSERT_EQ(comp.rc, 0) << comp.err;
    // Only the state compared: solving every saved state (the flowing ones by least squares)
    // was 90% of this test's time.
    const RunResult lin = quick(FJ_LINEAR_EXE, root, {"--in", comp.path(), "--state", "0.87"});
    ASSERT_EQ(lin.rc, 0) << lin.err;
    const RunResult sh =
        quick(FJ_SHEAR_EXE, root, {"--in", comp.path(), "--phi", "0.87", "--gamma0", "1e-6"});
    ASSERT_EQ(sh.rc, 0) << sh.err;

    const pipeline::LinearInput statics = pipeline::linear_input(store::read_artifact(lin.path()));
    const pipeline::LinearState* state = statics.at(0.87);
    ASSERT_NE(state, nullptr);
    ASSERT_EQ(state->status, linear::ResponseStatus::kRigid);
    const store::Artifact shear = store::read_artifact(sh.path());
    const double g = pipeline::shear_input(shear).g;
    const std::vector<double> cycles = pipeline::shear_cycle_g(shear);
    std::printf("mu = %s, phi = 0.87: G_static = %.9f (all stuck %.9f, %g sliding contacts); "
                "dynamic G per cycle:", mu, state->g, state->g_stuck, state->sliding);
    for (double c : cycles) std::printf(" %.9f", c);
    std::printf("; last / static - 1 = %.2e\n", g / state->g - 1.0);
    EXPECT_NEAR(g / state->g, 1.0, tolerance) << "mu = " << mu;
  }
}

}  // namespace
}  // namespace fj::stages::test
