// A stage's key is what it reads (issue 23): Params records every key read, and unkeyed_reads
// names those a key leaves out, so that finish_stage refuses to publish such an artifact.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/TempDir.h"
#include "params/Params.h"
#include "pipeline/StageCli.h"
#include "pipeline/StageKeys.h"
#include "store/StorePaths.h"

namespace fj::pipeline {
namespace {

const std::string kParams = R"(preset: t
relax:
  t_relax_min: 10.0
generate:
  N: 64
  seeds: [1]
compress:
  mu: [0.01]
  phi_max: 0.86
)";

const std::string kGenerate(64, '0');

TEST(KeyedReads, ParamsRecordEveryReadAlsoThroughCopiesButNotTheKeyItself) {
  const params::Params p = params::Params::parse(kParams, "t.yaml");
  EXPECT_TRUE(p.reads().empty());
  (void)p.resolved({"model.kn", "relax.T_th"});
  EXPECT_TRUE(p.reads().empty()) << "building a key is not a read";
  const params::Params copy = p;
  (void)copy.real("model.kt");
  (void)p.text("relax.rule");
  (void)p.reals("compress.save_fine");
  EXPECT_EQ(p.reads(), (std::set<std::string>{"compress.save_fine", "model.kt", "relax.rule"}));
  EXPECT_EQ(copy.reads(), p.reads());
}

TEST(KeyedReads, AReadThatTheKeyLeavesOutIsNamed) {
  const params::Params p = params::Params::parse(kParams, "t.yaml");
  const RunKey key = compress_key(p, 0.01, kGenerate);
  (void)p.real("compress.delta_phi");
  (void)p.real("model.kt");
  EXPECT_TRUE(unkeyed_reads(p, key.params).empty());
  (void)p.real("integrator.skin");    // never changes a result
  (void)p.integer("relax.max_steps");  // a cap
  (void)p.text("relax.rule");         // "cold": the cold rule's keys predate it
  EXPECT_TRUE(unkeyed_reads(p, key.params).empty());
  (void)p.real("relax.force_tol");  // the rule of rest's, not read under the cold rule
  (void)p.real("shear.omega");
  EXPECT_EQ(unkeyed_reads(p, key.params),
            (std::vector<std::string>{"relax.force_tol", "shear.omega"}));
}

TEST(KeyedReads, UnderTheRuleOfRestTheRuleAndItsTolerancesAreKeyed) {
  const params::Params p =
      params::Params::parse(kParams, "t.yaml", {"relax.rule=rest", "relax.force_tol=1e-4"});
  const RunKey key = compress_key(p, 0.01, kGenerate);
  (void)p.text("relax.rule");
  (void)p.real("relax.force_tol");
  (void)p.real("relax.P_floor");
  EXPECT_TRUE(unkeyed_reads(p, key.params).empty());
  const RunKey generate = generate_key(p, 1);
  EXPECT_EQ(unkeyed_reads(p, generate.params),
            (std::vector<std::string>{"relax.P_floor", "relax.force_tol", "relax.rule"}))
      << "the rule is not in generate's key";
}

TEST(KeyedReads, AStageThatReadsAParamItsKeyLeavesOutPublishesNothing) {
  test_support::TempDir dir;
  const params::Params p = params::Params::parse(kParams, "t.yaml");
  StageOptions options;
  options.root = dir.root().string();
  const auto run_with = [&](const std::string& extra_read) {
    const RunKey key = compress_key(p, 0.01, kGenerate);
    store::StageRun run(dir.root(), key.stage, key.version, key.params, key.inputs);
    const int rc = finish_stage(run, options, p, [&] {
      store::Content out;
      out.put_scalar("x", p.real("compress.delta_phi"));
      if (!extra_read.empty()) (void)p.real(extra_read);
      return out;
    });
    return std::pair{rc, run.output_path()};
  };
  const auto [bad, bad_path] = run_with("shear.omega");
  EXPECT_EQ(bad, 1);
  EXPECT_FALSE(std::filesystem::exists(bad_path)) << "nothing published";
  std::ifstream log(store::log_path(dir.root()));
  const std::string events((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(events.find("read params that are not in its key: shear.omega"), std::string::npos)
      << events;
}

}  // namespace
}  // namespace fj::pipeline
