// Integration: the stages generate -> compress -> shear run by hand on the smoke preset in a
// temporary folder, as a user would; every artifact passes the store's reader, bad input exits
// with 2, and a rerun gives the same key and content.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"
#include "store/StateIO.h"
#include "store/Table.h"

namespace fs = std::filesystem;
using namespace fj;

namespace {

struct Result {
  int code;
  std::string out, err;
};

// Runs a stage executable with arguments; returns its exit code, stdout and stderr.
Result run(const std::string& exe, const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "'" + exe + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class StateStages : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fj_stages_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string common() const {
    return "--params '" + std::string(FJ_SOURCE_DIR) + "/params/smoke.yaml' --root '" +
           (dir_ / "results").string() + "' --threads 1";
  }
  fs::path dir_;
};

TEST_F(StateStages, GenerateCompressShearByHand) {
  const Result g = run(FJ_GENERATE_EXE, common() + " --seed 1", dir_);
  ASSERT_EQ(g.code, 0) << g.err;
  const store::Artifact generated = store::read_artifact(trim(g.out));
  EXPECT_EQ(generated.provenance.stage, "generate");
  const dem::SystemState s0 = pipeline::generated_state(generated);
  EXPECT_EQ(s0.particles.size(), 64u);
  EXPECT_NEAR(s0.packing_fraction(), 0.75, 1e-12);

  const Result c = run(FJ_COMPRESS_EXE, common() + " --in " + trim(g.out) + " --mu 0.01", dir_);
  ASSERT_EQ(c.code, 0) << c.err;
  const store::Artifact compressed = store::read_artifact(trim(c.out));
  EXPECT_EQ(compressed.provenance.input_keys, std::vector<std::string>{generated.provenance.key});
  const pipeline::CompressInput index = pipeline::compress_input(compressed);
  ASSERT_GE(index.index.size(), 5u);
  EXPECT_NEAR(index.index.back().phi, 0.86, 1e-12);
  const dem::SystemState last = pipeline::compress_state(compressed, index.index.size() - 1);
  EXPECT_NEAR(last.packing_fraction(), 0.86, 1e-12);

  const Result sh =
      run(FJ_SHEAR_EXE, common() + " --in " + compressed.provenance.key + " --phi 0.86 --gamma0 1e-6", dir_);
  ASSERT_EQ(sh.code, 0) << sh.err;
  const store::Artifact sheared = store::read_artifact(trim(sh.out));
  const pipeline::ShearInput moduli = pipeline::shear_input(sheared);
  EXPECT_GT(moduli.g, 0.0) << "a jammed packing at phi = 0.86 has rigidity";
  EXPECT_EQ(moduli.mu, 0.01);
  EXPECT_EQ(moduli.omega, 0.01) << "the smoke preset's shear.omega, as recorded";
  EXPECT_EQ(pipeline::shear_cycle_g(sheared).size(), 2u);
  // The time series (read by no stage): the layout of ShearArtifact.h.
  EXPECT_GT(store::get_table(sheared.content, "observables/shear").rows(), 400u);

  // A rerun is a cache hit in name and bitwise in content.
  const Result again = run(FJ_SHEAR_EXE, common() + " --in " + trim(c.out) + " --phi 0.86 --gamma0 1e-6", dir_);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(trim(again.out), trim(sh.out));
  EXPECT_EQ(store::read_artifact(trim(again.out)).provenance.content_hash,
            sheared.provenance.content_hash);
}

TEST_F(StateStages, BadInputExitsWithTwoAndWritesNothing) {
  const Result bad_set = run(FJ_GENERATE_EXE, common() + " --seed 1 --set generate.N=63", dir_);
  EXPECT_EQ(bad_set.code, 2);
  EXPECT_NE(bad_set.err.find("generate.N = 63 must be even"), std::string::npos) << bad_set.err;
  const Result unknown = run(FJ_GENERATE_EXE, common() + " --seed 1 --set generate.phi=0.7", dir_);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("did you mean 'generate.phi_I'?"), std::string::npos) << unknown.err;
  const Result missing = run(FJ_COMPRESS_EXE, common() + " --in deadbeef --mu 0.1", dir_);
  EXPECT_EQ(missing.code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "results" / "store"));

  const Result g = run(FJ_GENERATE_EXE, common() + " --seed 2", dir_);
  ASSERT_EQ(g.code, 0);
  // A generate artifact holds one state: shear takes it with --mu, and --phi has no saved states
  // to choose among (tests/stages/test_state_inputs.cpp).
  const Result wrong = run(FJ_SHEAR_EXE, common() + " --in " + trim(g.out) + " --phi 0.75 --gamma0 1e-6", dir_);
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("holds one state"), std::string::npos) << wrong.err;
}

TEST_F(StateStages, ConvertToLammpsAndBackKeepsPositions) {
  const Result g = run(FJ_GENERATE_EXE, common() + " --seed 3", dir_);
  ASSERT_EQ(g.code, 0) << g.err;
  const fs::path data = dir_ / "pack.data";
  const Result to = run(FJ_CONVERT_EXE, "to-lammps --in " + trim(g.out) + " --out " + data.string(), dir_);
  ASSERT_EQ(to.code, 0) << to.err;
  const Result back = run(FJ_CONVERT_EXE, "from-lammps --in " + data.string() + " --root " +
                                              (dir_ / "results").string(), dir_);
  ASSERT_EQ(back.code, 0) << back.err;
  const dem::SystemState a = store::get_state(store::read_artifact(trim(g.out)).content);
  const dem::SystemState b = store::get_state(store::read_artifact(trim(back.out)).content);
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.y, b.particles.y);
  EXPECT_EQ(a.particles.diameter, b.particles.diameter);
  EXPECT_EQ(a.box.L, b.box.L);
}

TEST_F(StateStages, EveryStageExplainsItself) {
  for (const char* exe : {FJ_GENERATE_EXE, FJ_COMPRESS_EXE, FJ_SHEAR_EXE}) {
    const Result h = run(exe, "--help", dir_);
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("--params"), std::string::npos) << exe;
    EXPECT_NE(h.out.find("--set"), std::string::npos) << exe;
  }
}

}  // namespace
