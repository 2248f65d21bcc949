// shear and linear take any state artifact (docs/store.md, "Stage inputs"): a saved state of a
// compress artifact chosen by --state (index or phi), or the one state of a single-state
// artifact such as `convert from-lammps` makes, with --mu; and they refuse what does not fit
// (exit 2, nothing stored). On the smoke preset.

#include <cmath>
#include <cstdio>
#include <fstream>

#include "StageTestUtil.h"
#include "common/Lammps.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

class StateInputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const RunResult gen = stage(FJ_GENERATE_EXE, root(), {"--seed", "1"});
    ASSERT_EQ(gen.rc, 0) << gen.err;
    const RunResult comp = stage(FJ_COMPRESS_EXE, root(), {"--in", gen.path(), "--mu", "0.01"});
    ASSERT_EQ(comp.rc, 0) << comp.err;
    compress_ = comp.path();
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path root() { return dir_->root(); }
  static std::size_t stored(const std::string& stage_name) {
    const fs::path d = root() / "store" / stage_name;
    if (!fs::exists(d)) return 0;
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), {}));
  }
  // `convert from-lammps` of a data file: the artifact's path.
  static std::string from_lammps(const fs::path& data) {
    const RunResult c =
        run(FJ_CONVERT_EXE, {"from-lammps", "--in", data.string(), "--root", root().string()},
            dir_->path());
    EXPECT_EQ(c.rc, 0) << c.err;
    return c.path();
  }

  static TempDir* dir_;
  static std::string compress_;
};
TempDir* StateInputs::dir_ = nullptr;
std::string StateInputs::compress_;

TEST_F(StateInputs, StateChoosesTheRequestedSavedStateByIndexOrPhi) {
  const pipeline::CompressInput c = pipeline::compress_input(store::read_artifact(compress_));
  ASSERT_GE(c.index.size(), 4u);
  const std::size_t k = c.index.size() - 2;  // neither the first nor the last
  char phi_k[32];
  std::snprintf(phi_k, sizeof phi_k, "%.17g", c.index[k].phi);

  const RunResult by_index =
      stage(FJ_SHEAR_EXE, root(), {"--in", compress_, "--state", std::to_string(k), "--gamma0", "1e-4"});
  ASSERT_EQ(by_index.rc, 0) << by_index.err;
  const RunResult by_phi = stage(FJ_SHEAR_EXE, root(), {"--in", compress_, "--phi", phi_k, "--gamma0", "1e-4"});
  ASSERT_EQ(by_phi.rc, 0) << by_phi.err;
  const pipeline::ShearInput a = pipeline::shear_input(store::read_artifact(by_index.path()));
  const pipeline::ShearInput b = pipeline::shear_input(store::read_artifact(by_phi.path()));
  EXPECT_EQ(a.phi, c.index[k].phi);
  EXPECT_NE(a.phi, c.index[0].phi);
  EXPECT_EQ(a.mu, 0.01) << "the compression's own mu";
  EXPECT_EQ(a.g, b.g) << "--state " << k << " and --phi " << phi_k << " shear the same state";
  EXPECT_NE(a.key, b.key) << "the key holds the question as asked: an index, or a phi";

  // --state <phi> is --phi <phi>: the same question, the same artifact.
  const RunResult state_phi = stage(FJ_SHEAR_EXE, root(), {"--in", compress_, "--state", phi_k, "--gamma0", "1e-4"});
  ASSERT_EQ(state_phi.rc, 0) << state_phi.err;
  EXPECT_EQ(state_phi.path(), by_phi.path());

  // linear --state: the one row of that state, as the whole compression's linear has it.
  const RunResult one = stage(FJ_LINEAR_EXE, root(), {"--in", compress_, "--state", std::to_string(k)});
  ASSERT_EQ(one.rc, 0) << one.err;
  const RunResult all = stage(FJ_LINEAR_EXE, root(), {"--in", compress_});
  ASSERT_EQ(all.rc, 0) << all.err;
  const pipeline::LinearInput l1 = pipeline::linear_input(store::read_artifact(one.path()));
  const pipeline::LinearInput la = pipeline::linear_input(store::read_artifact(all.path()));
  ASSERT_EQ(l1.states.size(), 1u);
  ASSERT_EQ(la.states.size(), c.index.size());
  EXPECT_EQ(l1.states[0].phi, c.index[k].phi);
  EXPECT_EQ(l1.states[0].g, la.states[k].g);
}

// A state written as a LAMMPS data file and brought back by `convert from-lammps` can be sheared
// (with --mu) and solved by linear: finite G, the state's phi, and the friction asked for.
TEST_F(StateInputs, ConvertedDataFileCanBeShearedAndSolved) {
  const pipeline::CompressInput c = pipeline::compress_input(store::read_artifact(compress_));
  const fs::path data = dir_->path() / "ours.data";
  const std::string last = pipeline::compress_state_prefix(c.index.size() - 1);
  const RunResult to = run(FJ_CONVERT_EXE,
                           {"to-lammps", "--in", compress_, "--state", last, "--out", data.string()},
                           dir_->path());
  ASSERT_EQ(to.rc, 0) << to.err;
  const std::string converted = from_lammps(data);

  const RunResult sh = stage(FJ_SHEAR_EXE, root(), {"--in", converted, "--mu", "0.01", "--gamma0", "1e-4"});
  ASSERT_EQ(sh.rc, 0) << sh.err;
  const store::Artifact sheared = store::read_artifact(sh.path());
  const pipeline::ShearInput g = pipeline::shear_input(sheared);
  EXPECT_TRUE(std::isfinite(g.g)) << g.g;
  EXPECT_GT(g.g, 0.0) << "the jammed packing at phi = 0.86 is rigid";
  EXPECT_EQ(g.mu, 0.01);
  EXPECT_NEAR(g.phi, c.index.back().phi, 1e-12);
  EXPECT_EQ(sheared.provenance.input_keys,
            std::vector<std::string>{store::read_artifact(converted).provenance.key});

  const RunResult lin = stage(FJ_LINEAR_EXE, root(), {"--in", converted, "--mu", "0.01"});
  ASSERT_EQ(lin.rc, 0) << lin.err;
  const pipeline::LinearInput l = pipeline::linear_input(store::read_artifact(lin.path()));
  ASSERT_EQ(l.states.size(), 1u);
  EXPECT_TRUE(std::isfinite(l.states[0].g));
  EXPECT_GT(l.states[0].g, 0.0);
  EXPECT_GT(l.states[0].z, 3.0) << "the contacts are found again from the positions";
  EXPECT_EQ(l.mu, 0.01);

  // Another friction is another question.
  const RunResult other = stage(FJ_SHEAR_EXE, root(), {"--in", converted, "--mu", "0", "--gamma0", "1e-4"});
  ASSERT_EQ(other.rc, 0) << other.err;
  EXPECT_NE(other.path(), sh.path());
}

// A packing LAMMPS made itself (random disks relaxed under the benchmark's pair_style granular,
// then write_data), converted and sheared: finite G.
TEST_F(StateInputs, LammpsPackingConvertedThenShearedGivesFiniteG) {
  FJ_REQUIRE_LAMMPS(lmp);
  const fs::path work = dir_->path() / "lammps";
  fs::create_directories(work);
  const double small = 1.0 / 1.4, phi = 0.86;
  const double area = 32 * M_PI / 4 * (1.0 + small * small);
  const double L = std::sqrt(area / phi);
  char script[2048];
  std::snprintf(script, sizeof script,
                "units lj\ndimension 2\natom_style sphere\nboundary p p p\natom_modify map array\n"
                "region box prism 0 %.17g 0 %.17g -0.5 0.5 0 0 0\ncreate_box 2 box\n"
                "create_atoms 1 random 32 4321 NULL\ncreate_atoms 2 random 32 4328 NULL\n"
                "set type 1 diameter 1.0\nset type 2 diameter %.17g\n"
                "set group all density/disc %.17g\nvelocity all set 0 0 0\n"
                "comm_modify vel yes\npair_style granular\n"
                "pair_coeff * * hooke 1.0 1.0 tangential linear_history 1.0 1.0 0.01 damping velocity\n"
                "timestep 0.05\nfix integ all nve/sphere disc\nfix e2d all enforce2d\n"
                "run 4000\nwrite_data pack.data\n",
                L, L, small, 4.0 / M_PI);
  test_support::run_lammps(*lmp, work, script);
  const std::string converted = from_lammps(work / "pack.data");
  const RunResult sh = stage(FJ_SHEAR_EXE, root(), {"--in", converted, "--mu", "0.01", "--gamma0", "1e-4"});
  ASSERT_EQ(sh.rc, 0) << sh.err;
  const pipeline::ShearInput g = pipeline::shear_input(store::read_artifact(sh.path()));
  EXPECT_TRUE(std::isfinite(g.g)) << g.g;
  EXPECT_NEAR(g.phi, phi, 1e-9);
}

// What does not fit is refused before any work: exit 2, the reason, nothing stored or logged.
TEST_F(StateInputs, AnImpossibleDataFileIsRefusedAtConvertNamingFileAndLine) {
  // Two atoms at one position used to pass convert and fail in linear ("contact (0, 2) whose
  // disks do not overlap"); now convert refuses it as bad input, before any event.
  const fs::path data = dir_->path() / "same-place.data";
  std::ofstream(data) << "t\n\n2 atoms\n0 4 xlo xhi\n0 4 ylo yhi\n\nAtoms\n\n"
                         "1 1 1 1.9 1 1 0\n2 1 1 1.9 1 1 0\n";
  const std::size_t events = read_lines(root() / "events.jsonl").size();
  const RunResult c =
      run(FJ_CONVERT_EXE, {"from-lammps", "--in", data.string(), "--root", root().string()},
          dir_->path());
  EXPECT_EQ(c.rc, 2) << c.err;
  EXPECT_NE(c.err.find(data.string() + ": LAMMPS data file, line 10: atoms 1 and 2 are at the "
                       "same position"), std::string::npos) << c.err;
  EXPECT_EQ(read_lines(root() / "events.jsonl").size(), events);
}

TEST_F(StateInputs, MismatchedChoicesAreRefusedAndNothingIsStored) {
  const pipeline::CompressInput c = pipeline::compress_input(store::read_artifact(compress_));
  const fs::path data = dir_->path() / "refused.data";
  const RunResult to = run(FJ_CONVERT_EXE,
                           {"to-lammps", "--in", compress_, "--state", pipeline::compress_state_prefix(0),
                            "--out", data.string()},
                           dir_->path());
  ASSERT_EQ(to.rc, 0) << to.err;
  const std::string converted = from_lammps(data);
  const std::size_t shears = stored("shear"), linears = stored("linear");
  const std::size_t events = read_lines(root() / "events.jsonl").size();
  ASSERT_GT(events, 0u);
  const std::string past = std::to_string(c.index.size());
  struct Case {
    const char* exe;
    std::vector<std::string> args;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {FJ_SHEAR_EXE, {"--in", compress_, "--state", past}, "saved states, numbered from 0"},
      {FJ_SHEAR_EXE, {"--in", compress_, "--state", "abc"}, "give the index of a saved state"},
      {FJ_SHEAR_EXE, {"--in", compress_, "--state", "1.5"}, "0 < phi < 1"},
      {FJ_SHEAR_EXE, {"--in", compress_, "--state", "0.123"}, "no state at phi = 0.123"},
      {FJ_SHEAR_EXE, {"--in", compress_, "--state", "1", "--phi", "0.86"}, "excludes"},
      {FJ_SHEAR_EXE, {"--in", compress_, "--phi", "0.86", "--mu", "0.1"}, "--mu is for a single-state"},
      {FJ_SHEAR_EXE, {"--in", converted}, "records no friction: give --mu"},
      {FJ_SHEAR_EXE, {"--in", converted, "--mu", "0.01", "--phi", "0.86"}, "holds one state"},
      {FJ_SHEAR_EXE, {"--in", converted, "--mu", "0.01", "--state", "0"}, "holds one state"},
      {FJ_SHEAR_EXE, {"--in", converted, "--mu", "nan"}, "is not a finite number"},
      {FJ_SHEAR_EXE, {"--in", converted, "--mu=-0.5"}, "out of range"},
      {FJ_LINEAR_EXE, {"--in", compress_, "--state", past}, "saved states, numbered from 0"},
      {FJ_LINEAR_EXE, {"--in", compress_, "--mu", "0.1"}, "--mu is for a single-state"},
      {FJ_LINEAR_EXE, {"--in", converted}, "records no friction: give --mu"},
      {FJ_LINEAR_EXE, {"--in", converted, "--mu", "0.01", "--state", "0"}, "holds one state"},
      {FJ_LINEAR_EXE, {"--in", converted, "--mu", "inf"}, "is not a finite number"},
  };
  for (const Case& k : cases) {
    std::vector<std::string> args = k.args;
    if (std::string(k.exe) == FJ_SHEAR_EXE) args.insert(args.end(), {"--gamma0", "1e-4"});
    const RunResult r = stage(k.exe, root(), args);
    std::string shown;
    for (const std::string& a : args) shown += a + " ";
    EXPECT_EQ(r.rc, 2) << shown << r.err;
    EXPECT_NE(r.err.find(k.reason), std::string::npos) << shown << "\n" << r.err;
  }
  EXPECT_EQ(stored("shear"), shears);
  EXPECT_EQ(stored("linear"), linears);
  EXPECT_EQ(read_lines(root() / "events.jsonl").size(), events) << "refused before any run starts";
}

}  // namespace
}  // namespace fj::stages::test
