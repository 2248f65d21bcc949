// compress under the rule of rest and check_rest, run by hand on the smoke preset (docs/rest.md):
// the rest test of every saved state in the index, the rule's params in the key (and the cold
// rule's key unchanged by them), and check_rest's table and exit code.

#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "StageTestUtil.h"
#include "params/Params.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/runs/JammingScan.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/cli/StageKeys.h"
#include "store/Artifact.h"
#include "store/Sha256.h"
#include "store/Checkpoint.h"

namespace fj::stages::test {
namespace {

const std::vector<std::string> kRest = {"--set", "relax.rule=rest", "--set", "relax.t_verify=20"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(RestStage, TheIndexCarriesTheRestTestAndTheKeyTheRule) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::vector<std::string> in = {"--in", gen.path(), "--mu", "0.01"};
  const RunResult cold = stage(FJ_COMPRESS_EXE, dir.root(), in);
  const std::size_t events = read_lines(dir.root() / "events.jsonl").size();
  // Issue 40: a key of the rule of rest under the cold rule did nothing, silently; refused.
  const RunResult cold_with_tol =
      stage(FJ_COMPRESS_EXE, dir.root(), with(in, {"--set", "relax.force_tol=0.5"}));
  EXPECT_EQ(cold_with_tol.rc, 2) << cold_with_tol.err;
  EXPECT_NE(cold_with_tol.err.find("--set relax.force_tol=0.5: relax.force_tol is read only "
                                   "under relax.rule = rest, and here relax.rule = cold (default)"),
            std::string::npos)
      << cold_with_tol.err;
  EXPECT_EQ(read_lines(dir.root() / "events.jsonl").size(), events) << "refused before any event";
  const RunResult rest = stage(FJ_COMPRESS_EXE, dir.root(), with(in, kRest));
  const RunResult looser =
      stage(FJ_COMPRESS_EXE, dir.root(), with(with(in, kRest), {"--set", "relax.force_tol=1e-2"}));
  for (const RunResult* r : {&cold, &rest, &looser}) ASSERT_EQ(r->rc, 0) << r->err;
  EXPECT_NE(cold.path(), rest.path());
  EXPECT_NE(rest.path(), looser.path()) << "force_tol is in the key of the rule of rest";

  const pipeline::CompressInput c = pipeline::compress_input(store::read_artifact(rest.path()));
  EXPECT_EQ(c.relax_rule, "rest");
  EXPECT_EQ(c.rule_label(), "rest 0.001/1e-08");
  ASSERT_FALSE(c.index.empty());
  for (const pipeline::CompressRow& row : c.index) {
    EXPECT_TRUE(row.rest_class == 1 || row.rest_class == 2) << "phi " << row.phi;
    EXPECT_LT(row.temperature, 1e-8);
    if (row.rest_class == 1) {
      EXPECT_LE(row.force_ratio, 1e-3);
      EXPECT_LE(row.pressure_change, 1e-3);
      EXPECT_GE(row.relax_time, 20.0);
    } else {
      EXPECT_LT(row.static_pressure, 1e-8);
    }
  }
  EXPECT_EQ(pipeline::compress_input(store::read_artifact(cold.path())).rule_label(), "cold");

  // check_rest: a header and one row per state in the window; exit 0 (all kept) or 3.
  const RunResult check = stage(FJ_CHECK_REST_EXE, dir.root(),
                                {"--in", rest.path(), "--time", "50", "--phi-min", "0.85"});
  EXPECT_TRUE(check.rc == 0 || check.rc == 3) << check.err;
  std::istringstream lines(check.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("state\tphi\tclass_before", 0), 0u) << line;
  std::size_t rows = 0, expected = 0;
  while (std::getline(lines, line)) ++rows;
  for (const pipeline::CompressRow& row : c.index) expected += row.phi >= 0.85 - 1e-12;
  EXPECT_EQ(rows, expected);
  EXPECT_NE(check.err.find("kept their class"), std::string::npos) << check.err;
  const RunResult empty = stage(FJ_CHECK_REST_EXE, dir.root(),
                                {"--in", rest.path(), "--phi-min", "0.99"});
  EXPECT_EQ(empty.rc, 2) << "no state in the window: bad input";
}

// find_phic on a compression under the rule: version 2 (the key plan predicts), and phi_c never a
// state the rule classed unjammed; on the cold compression of the same gas, version 1 as before.
TEST(RestStage, FindPhicOfARestCompressionIsVersionTwoAndNeverARuleUnjammedState) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::vector<std::string> in = {"--in", gen.path(), "--mu", "0.01"};
  const RunResult rest = stage(FJ_COMPRESS_EXE, dir.root(), with(in, kRest));
  const RunResult cold = stage(FJ_COMPRESS_EXE, dir.root(), in);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  ASSERT_EQ(cold.rc, 0) << cold.err;
  for (const bool under_rest : {true, false}) {
    const RunResult& c = under_rest ? rest : cold;
    const RunResult f = stage(FJ_FIND_PHIC_EXE, dir.root(),
                              under_rest ? with({"--in", c.path()}, kRest)
                                         : std::vector<std::string>{"--in", c.path()});
    ASSERT_EQ(f.rc, 0) << f.err;
    const store::Artifact a = store::read_artifact(f.path());
    const store::Artifact compress = store::read_artifact(c.path());
    EXPECT_EQ(a.provenance.algorithm_version, under_rest ? 2 : 1);
    // The key, read off its own text by hand (not by the stage's key function, which plan shares:
    // MakeDag's rules check that the two agree): the hash of the text, which names the stage,
    // the version (2 under the rule: it reads the compression's classes) and the compression.
    const std::string& text = a.provenance.key_text;
    EXPECT_EQ(store::Sha256::of(text), a.provenance.key);
    EXPECT_NE(text.find("stage \"find_phic\"\nalgorithm_version " + std::string(under_rest ? "2" : "1") + "\n"),
              std::string::npos) << text;
    EXPECT_NE(text.find("inputs [\"" + compress.provenance.key + "\"]"), std::string::npos) << text;
    const pipeline::PhicResult phic = pipeline::phic_result(a);
    const pipeline::CompressInput ci = pipeline::compress_input(compress);
    ASSERT_LT(phic.index, ci.index.size());
    // By the rule's own definition, not by the function the stage uses: under the rule a state
    // is unjammed when it relaxed to a static pressure below relax.P_floor (1e-8).
    if (under_rest) {
      EXPECT_EQ(ci.index[phic.index].rest_class, 1.0) << "phi_c is a balanced state";
      EXPECT_GE(ci.index[phic.index].static_pressure, 1e-8) << "phi_c " << phic.phi_c;
    }
    // The linear artifact carries each state's class from the index (the report and Fig S4
    // read it there): the states below phi_c under the rule are unjammed by it, none under cold.
    const RunResult lin = stage(FJ_LINEAR_EXE, dir.root(),
                                under_rest ? with({"--in", c.path()}, kRest)
                                           : std::vector<std::string>{"--in", c.path()});
    ASSERT_EQ(lin.rc, 0) << lin.err;
    const pipeline::LinearInput l = pipeline::linear_input(store::read_artifact(lin.path()));
    ASSERT_EQ(l.states.size(), ci.index.size());
    std::size_t unjammed = 0;
    for (std::size_t k = 0; k < l.states.size(); ++k) {
      EXPECT_EQ(l.states[k].unjammed_by_rule, under_rest && ci.index[k].static_pressure < 1e-8)
          << k << ": P = " << ci.index[k].static_pressure;
      unjammed += l.states[k].unjammed_by_rule;
    }
    if (under_rest) EXPECT_GT(unjammed, 0u) << "the smoke compression starts below phi_c";
    else EXPECT_EQ(unjammed, 0u);
  }
}

TEST(RestStage, ACoarseStepOffTheFineGridIsRefusedBeforeAnyEvent) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::size_t events = read_lines(dir.root() / "events.jsonl").size();
  // smoke's delta_phi is 2e-3 (params/smoke.yaml): 2.5e-3 is not a whole number of its steps.
  const RunResult r = stage(FJ_COMPRESS_EXE, dir.root(),
                            with({"--in", gen.path(), "--mu", "0.01"},
                                 with(kRest, {"--set", "compress.coarse_delta_phi=2.5e-3"})));
  EXPECT_EQ(r.rc, 2) << r.err;
  // Issue 40: it blamed smoke.yaml; the value came from the command line, and the message says so.
  EXPECT_NE(r.err.find("--set compress.coarse_delta_phi=2.5e-3: compress.coarse_delta_phi = "
                       "0.0025 (--set compress.coarse_delta_phi=2.5e-3) must be a whole multiple "
                       "of compress.delta_phi = 0.002 ("),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("smoke.yaml:"), std::string::npos) << "delta_phi's line: " << r.err;
  EXPECT_EQ(read_lines(dir.root() / "events.jsonl").size(), events);
}

TEST(RestStage, ACompressionPausedAtItsTimeLimitGoesOnToTheSameArtifact) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::vector<std::string> in = with({"--in", gen.path(), "--mu", "0.01"}, kRest);
  const RunResult whole = stage(FJ_COMPRESS_EXE, dir.root(), in);
  ASSERT_EQ(whole.rc, 0) << whole.err;
  const store::Artifact uninterrupted = store::read_artifact(whole.path());
  const std::string key = uninterrupted.provenance.key;
  const fs::path checkpoint = store::checkpoint_path(dir.root(), "compress", key);
  EXPECT_FALSE(fs::exists(checkpoint)) << "a finished run leaves no checkpoint";

  // --time-limit 0: each run stops after one more step, with a checkpoint, exit 4.
  for (int pause = 0; pause < 3; ++pause) {
    const RunResult part = stage(FJ_COMPRESS_EXE, dir.root(), with(in, {"--time-limit", "0"}));
    ASSERT_EQ(part.rc, 4) << part.err;
    EXPECT_NE(part.err.find("run the same command again"), std::string::npos) << part.err;
    EXPECT_TRUE(fs::exists(checkpoint));
    if (pause > 0) {
      EXPECT_NE(part.err.find("going on from"), std::string::npos) << part.err;
    }
  }
  const std::vector<std::string> events = read_lines(dir.root() / "events.jsonl");
  EXPECT_NE(events.back().find("paused: stopped at the time limit"), std::string::npos)
      << events.back();

  const RunResult rest = stage(FJ_COMPRESS_EXE, dir.root(), in);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  EXPECT_EQ(rest.path(), whole.path());
  const store::Artifact resumed = store::read_artifact(rest.path());
  EXPECT_EQ(resumed.provenance.content_hash, uninterrupted.provenance.content_hash)
      << "paused three times, the compression publishes what one run did";
  EXPECT_NE(resumed.provenance.execution.find("resumed_from"), std::string::npos)
      << resumed.provenance.execution;
  EXPECT_FALSE(fs::exists(checkpoint)) << "published: the checkpoint is removed";
}

TEST(RestStage, ACheckpointThatDoesNotVerifyIsRefusedNotIgnored) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::vector<std::string> in = with({"--in", gen.path(), "--mu", "0.01"}, kRest);
  const RunResult part = stage(FJ_COMPRESS_EXE, dir.root(), with(in, {"--time-limit", "0"}));
  ASSERT_EQ(part.rc, 4) << part.err;
  const fs::path folder = dir.root() / "checkpoints" / "compress";
  ASSERT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  const fs::path own = fs::directory_iterator(folder)->path();

  // The checkpoint of one key at the place of another's: refused, naming the file.
  const RunResult cold = stage(FJ_COMPRESS_EXE, dir.root(), {"--in", gen.path(), "--mu", "0.01"});
  ASSERT_EQ(cold.rc, 0) << cold.err;
  const fs::path cold_checkpoint =
      folder / fs::path(cold.path()).filename();  // <key>.h5, the cold rule's key
  fs::copy_file(own, cold_checkpoint);
  std::size_t events = read_lines(dir.root() / "events.jsonl").size();
  const RunResult other = stage(FJ_COMPRESS_EXE, dir.root(), {"--in", gen.path(), "--mu", "0.01"});
  EXPECT_EQ(other.rc, 2) << other.err;
  EXPECT_NE(other.err.find(cold_checkpoint.string()), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("not of"), std::string::npos) << other.err;
  EXPECT_EQ(read_lines(dir.root() / "events.jsonl").size(), events) << "refused before any event";

  // Its own checkpoint with a byte appended: refused, and left where it is.
  std::ofstream(own, std::ios::app) << "x";
  const RunResult appended = stage(FJ_COMPRESS_EXE, dir.root(), in);
  EXPECT_EQ(appended.rc, 2) << appended.err;
  EXPECT_NE(appended.err.find(own.string()), std::string::npos) << appended.err;
  EXPECT_TRUE(fs::exists(own));
  EXPECT_EQ(read_lines(dir.root() / "events.jsonl").size(), events);
}

// Issue 40: `echo x > <root>/checkpoints` was found at the first checkpoint, ten minutes in; a
// folder in a checkpoint's place read "not a readable artifact: no such file". Both are refused
// before any event, saying what is there.
TEST(RestStage, ACheckpointPlaceThatIsNotAFileOrFolderIsRefusedBeforeTheRun) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const std::vector<std::string> in = {"--in", gen.path(), "--mu", "0.01"};
  const fs::path log = dir.root() / "events.jsonl";
  { std::ofstream(dir.root() / "checkpoints") << "x\n"; }
  std::size_t events = read_lines(log).size();
  const RunResult blocked = stage(FJ_COMPRESS_EXE, dir.root(), in);
  EXPECT_EQ(blocked.rc, 2) << blocked.err;
  EXPECT_NE(blocked.err.find((dir.root() / "checkpoints").string() +
                             ": is a regular file, not a folder"),
            std::string::npos)
      << blocked.err;
  EXPECT_EQ(read_lines(log).size(), events) << "refused before any event";
  const RunResult without = stage(FJ_COMPRESS_EXE, dir.root(), with(in, {"--checkpoint-every", "0"}));
  ASSERT_EQ(without.rc, 0) << "no checkpoints asked for: nothing to refuse. " << without.err;

  fs::remove(dir.root() / "checkpoints");
  const fs::path place = store::checkpoint_path(dir.root(), "compress",
                                                fs::path(without.path()).stem().string());
  fs::create_directories(place);  // a folder where the checkpoint of this key goes
  events = read_lines(log).size();
  const RunResult folder = stage(FJ_COMPRESS_EXE, dir.root(), in);
  EXPECT_EQ(folder.rc, 2) << folder.err;
  EXPECT_NE(folder.err.find(place.string() + ": not a readable artifact: it is a folder"),
            std::string::npos)
      << folder.err;
  EXPECT_EQ(read_lines(log).size(), events);
  EXPECT_TRUE(fs::is_directory(place)) << "left where it is";
}

// Issue 40: check_rest offered --out ("also copy the artifact") and wrote nothing; a fifo or a
// folder given as --in read "no such file".
TEST(RestStage, CheckRestHasNoOutAndSaysWhatItsInputIs) {
  TempDir dir;
  const RunResult gen = stage(FJ_GENERATE_EXE, dir.root(), {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const RunResult comp = stage(FJ_COMPRESS_EXE, dir.root(), {"--in", gen.path(), "--mu", "0.01"});
  ASSERT_EQ(comp.rc, 0) << comp.err;
  const fs::path copy = dir.root() / "copy.h5";
  const RunResult out = stage(FJ_CHECK_REST_EXE, dir.root(),
                              {"--in", comp.path(), "--time", "1", "--out", copy.string()});
  EXPECT_EQ(out.rc, 2) << out.err;
  EXPECT_NE(out.err.find("--out"), std::string::npos) << out.err;
  EXPECT_FALSE(fs::exists(copy));
  const RunResult help = stage(FJ_CHECK_REST_EXE, dir.root(), {"--help"});
  EXPECT_EQ(help.out.find("--out"), std::string::npos) << help.out;

  const fs::path fifo = dir.root() / "a-fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
  const RunResult from_fifo = stage(FJ_CHECK_REST_EXE, dir.root(), {"--in", fifo.string()});
  EXPECT_EQ(from_fifo.rc, 2) << from_fifo.err;
  EXPECT_NE(from_fifo.err.find(fifo.string() + ": not a readable artifact: it is a fifo"),
            std::string::npos)
      << from_fifo.err;
  const RunResult from_folder = stage(FJ_CHECK_REST_EXE, dir.root(), {"--in", dir.root().string()});
  EXPECT_EQ(from_folder.rc, 2) << from_folder.err;
  EXPECT_NE(from_folder.err.find("it is a folder, not a file"), std::string::npos) << from_folder.err;
}

}  // namespace
}  // namespace fj::stages::test
