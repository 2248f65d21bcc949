// The linear stage and the static methods run by hand on the smoke preset: generate -> compress
// -> linear (one and two threads: the same key and content, issue 10 test 5) -> find_phic with
// find_phic.method = static -> fit_g0_dz with fit.g_lin_method = static and no shear at all;
// the refusals (exit 2, nothing logged).

#include <cstdio>

#include "StageTestUtil.h"
#include "linear/StaticResponse.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/cli/InputError.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

const std::vector<std::string> kStatic = {"--set", "find_phic.method=static"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

class LinearStage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    for (const char* seed : {"1", "2"}) {
      const RunResult gen = stage(FJ_GENERATE_EXE, root(), {"--seed", seed});
      ASSERT_EQ(gen.rc, 0) << gen.err;
      const RunResult comp = stage(FJ_COMPRESS_EXE, root(), {"--in", gen.path(), "--mu", "0.01"});
      ASSERT_EQ(comp.rc, 0) << comp.err;
      compress_.push_back(comp.path());
      const RunResult lin = stage(FJ_LINEAR_EXE, root(), {"--in", comp.path()});
      ASSERT_EQ(lin.rc, 0) << lin.err;
      linear_.push_back(lin.path());
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path root() { return dir_->root(); }

  static TempDir* dir_;
  static std::vector<std::string> compress_, linear_;
};
TempDir* LinearStage::dir_ = nullptr;
std::vector<std::string> LinearStage::compress_, LinearStage::linear_;

TEST_F(LinearStage, EveryStateSolvedTheSameForOneAndTwoThreads) {
  const store::Artifact a = store::read_artifact(linear_[0]);
  const store::Artifact c = store::read_artifact(compress_[0]);
  EXPECT_EQ(a.provenance.stage, "linear");
  EXPECT_EQ(a.provenance.input_keys, std::vector<std::string>{c.provenance.key});
  const pipeline::LinearInput in = pipeline::linear_input(a);
  const std::vector<double> grid = pipeline::compress_input(c).phis();
  ASSERT_EQ(in.states.size(), grid.size());
  std::size_t rigid = 0, unjammed = 0;
  for (std::size_t k = 0; k < in.states.size(); ++k) {
    EXPECT_EQ(in.states[k].phi, grid[k]);
    if (in.states[k].status == linear::ResponseStatus::kRigid) {
      ++rigid;
      EXPECT_GT(in.states[k].g, 0.0) << "phi " << in.states[k].phi;
    }
    if (in.states[k].status == linear::ResponseStatus::kUnjammed) {
      ++unjammed;
      EXPECT_EQ(in.states[k].g, 0.0);
    }
  }
  EXPECT_GT(rigid, 0u);
  EXPECT_GT(unjammed, 0u) << "the smoke compression starts at phi_I = 0.75, unjammed";
  // The stage's row is the library's answer for that state under the compression's own law.
  const std::size_t last = in.states.size() - 1;
  const linear::StaticResult r = linear::static_response(
      pipeline::compress_state(c, last), pipeline::contact_law_of(c));
  EXPECT_EQ(in.states[last].g, r.response.g);
  EXPECT_EQ(in.states[last].g_stuck, r.all_stuck.g);

  // Issue 10, test 5: two threads, another root: the same key and the same content.
  TempDir other;
  // The input must be in the other store too (an input from outside the store is refused).
  const fs::path input_copy =
      other.root() / fs::path(compress_[0]).lexically_relative(root());
  fs::create_directories(input_copy.parent_path());
  fs::copy_file(compress_[0], input_copy);
  const RunResult two = run(FJ_LINEAR_EXE,
                            {"--params", FJ_SMOKE_PARAMS, "--root", other.root().string(),
                             "--threads", "2", "--in", compress_[0]},
                            other.path());
  ASSERT_EQ(two.rc, 0) << two.err;
  EXPECT_EQ(fs::path(two.path()).filename(), fs::path(linear_[0]).filename());
  EXPECT_EQ(store::read_artifact(two.path()).provenance.content_hash, a.provenance.content_hash);
}

TEST_F(LinearStage, StaticPhiCIsTheFirstStateAboveTheThreshold) {
  const RunResult fp =
      stage(FJ_FIND_PHIC_EXE, root(), with({"--in", compress_[0], "--linear", linear_[0]}, kStatic));
  ASSERT_EQ(fp.rc, 0) << fp.err;
  const store::Artifact a = store::read_artifact(fp.path());
  EXPECT_EQ(a.provenance.input_keys.size(), 2u);
  const pipeline::PhicResult s = pipeline::phic_result(a);
  const pipeline::LinearInput in = pipeline::linear_input(store::read_artifact(linear_[0]));
  const double g_th = s.g_th;
  std::size_t first = 0;
  while (first < in.states.size() && !(in.states[first].g > g_th)) ++first;
  ASSERT_LT(first, in.states.size());
  EXPECT_EQ(s.phi_c, in.states[first].phi);
  EXPECT_TRUE(s.by_static);
  EXPECT_EQ(s.trials.size(), in.states.size()) << "every state";
  for (const pipeline::PhicTrial& t : s.trials) EXPECT_EQ(t.phase, pipeline::PhicPhase::kStatic);

  // The dynamic find_phic of the same compression is another artifact.
  const RunResult dynamic = stage(FJ_FIND_PHIC_EXE, root(), {"--in", compress_[0]});
  ASSERT_EQ(dynamic.rc, 0) << dynamic.err;
  EXPECT_NE(dynamic.path(), fp.path());
}

TEST_F(LinearStage, StaticG0FitNeedsNoShear) {
  std::vector<std::string> args = with({"--set", "fit.g_lin_method=static"}, kStatic);
  for (std::size_t s = 0; s < 2; ++s) {
    const RunResult fp = stage(FJ_FIND_PHIC_EXE, root(),
                               with({"--in", compress_[s], "--linear", linear_[s]}, kStatic));
    ASSERT_EQ(fp.rc, 0) << fp.err;
    args.insert(args.end(), {"--phic", fp.path(), "--linear", linear_[s]});
  }
  const RunResult fit = stage(FJ_FIT_G0_DZ_EXE, root(), args);
  ASSERT_EQ(fit.rc, 0) << fit.err;
  const store::Artifact a = store::read_artifact(fit.path());
  EXPECT_EQ(a.provenance.input_keys.size(), 4u) << "two find_phic and two linear artifacts";
  const pipeline::GLinTable g_lin = pipeline::g_lin_table_of(a);
  ASSERT_EQ(g_lin.rows.size(), 4u) << "two samples x figures.fig5.dphi = [2e-3, 4e-3] of smoke";
  for (const pipeline::GLinRow& r : g_lin.rows) {
    EXPECT_EQ(r.by_static, 1.0);
    EXPECT_EQ(r.amplitudes, 0.0);
    EXPECT_GT(r.g_lin, 0.0);
  }
}

TEST_F(LinearStage, RefusesWhatItCannotUse) {
  const fs::path log = root() / "events.jsonl";
  const std::size_t events = read_lines(log).size();
  const RunResult not_compress = stage(FJ_LINEAR_EXE, root(), {"--in", linear_[0]});
  EXPECT_EQ(not_compress.rc, 2);
  EXPECT_NE(not_compress.err.find("must be a compress artifact, not linear"), std::string::npos)
      << not_compress.err;
  const RunResult no_linear = stage(FJ_FIND_PHIC_EXE, root(), with({"--in", compress_[0]}, kStatic));
  EXPECT_EQ(no_linear.rc, 2);
  EXPECT_NE(no_linear.err.find("needs --linear"), std::string::npos) << no_linear.err;
  const RunResult unwanted =
      stage(FJ_FIND_PHIC_EXE, root(), {"--in", compress_[0], "--linear", linear_[0]});
  EXPECT_EQ(unwanted.rc, 2);
  const RunResult other_sample = stage(
      FJ_FIND_PHIC_EXE, root(), with({"--in", compress_[0], "--linear", linear_[1]}, kStatic));
  EXPECT_EQ(other_sample.rc, 2);
  EXPECT_NE(other_sample.err.find("linear artifact of the --in compress"), std::string::npos)
      << other_sample.err;
  const RunResult bad_residual =
      stage(FJ_LINEAR_EXE, root(), {"--in", compress_[0], "--set", "linear.max_residual=0"});
  EXPECT_EQ(bad_residual.rc, 2);
  EXPECT_EQ(read_lines(log).size(), events) << "refusals log nothing";

  // A solve that misses linear.max_residual with no floppy mode to explain it is loud: exit 1,
  // the state named, a `failed` event, no artifact.
  const RunResult strict =
      stage(FJ_LINEAR_EXE, root(), {"--in", compress_[0], "--set", "linear.max_residual=1e-30"});
  EXPECT_EQ(strict.rc, 1);
  EXPECT_NE(strict.err.find("the static solve of state"), std::string::npos) << strict.err;
  const auto lines = read_lines(log);
  ASSERT_EQ(lines.size(), events + 2);
  EXPECT_NE(lines.back().find("\"type\":\"failed\""), std::string::npos) << lines.back();
  EXPECT_EQ(strict.out, "");
}

// Issue 40: linear of a whole compression read the input's layout only inside its run (exit 1
// after a started/failed pair); every stage checks its inputs before its first event.
TEST_F(LinearStage, ACompressionOfAnotherLayoutIsRefusedBeforeAnyEvent) {
  store::Artifact a = store::read_artifact(compress_[0]);
  a.content.set_layout("compress 2");  // a newer writer's, its hash rewritten so that it verifies
  TempDir other;
  const fs::path file = other.root() / "store" / "compress" / fs::path(compress_[0]).filename();
  fs::create_directories(file.parent_path());
  store::write_artifact(file, a.content, a.provenance);
  for (const std::vector<std::string>& choice :
       {std::vector<std::string>{}, std::vector<std::string>{"--state", "0"}}) {
    std::vector<std::string> args = {"--in", file.string()};
    args.insert(args.end(), choice.begin(), choice.end());
    const RunResult r = stage(FJ_LINEAR_EXE, other.root(), args);
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_NE(r.err.find("layout 'compress 2'"), std::string::npos) << r.err;
    EXPECT_TRUE(read_lines(other.root() / "events.jsonl").empty()) << "nothing logged";
  }
}

}  // namespace
}  // namespace fj::stages::test
