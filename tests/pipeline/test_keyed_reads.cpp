// A stage's key is what it reads (issue 23): Params records every key read, and unkeyed_reads
// names those a key leaves out, so that finish_stage refuses to publish such an artifact.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/TempDir.h"
#include "params/Params.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/StageCli.h"
#include "pipeline/cli/StageKeys.h"
#include "products/Registry.h"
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
  const params::Params p =
      params::Params::parse(kParams, "t.yaml", {}, products::pipeline_schema());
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
  const params::Params p =
      params::Params::parse(kParams, "t.yaml", {}, products::pipeline_schema());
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
  const params::Params p = params::Params::parse(
      kParams, "t.yaml", {"relax.rule=rest", "relax.force_tol=1e-4"}, products::pipeline_schema());
  const RunKey key = compress_key(p, 0.01, kGenerate);
  (void)p.text("relax.rule");
  (void)p.real("relax.force_tol");
  (void)p.real("relax.P_floor");
  EXPECT_TRUE(unkeyed_reads(p, key.params).empty());
  const RunKey generate = generate_key(p, 1);
  // (compress's key read coarse_delta_phi to know whether fine_above is keyed.)
  EXPECT_EQ(unkeyed_reads(p, generate.params),
            (std::vector<std::string>{"compress.coarse_delta_phi", "relax.P_floor",
                                      "relax.force_tol", "relax.rule"}))
      << "the rule is not in generate's key";
}

TEST(KeyedReads, TheRelaxationMethodChangesTheKeysOnlyWhenChosen) {
  const params::Params base =
      params::Params::parse(kParams, "t.yaml", {"relax.rule=rest"}, products::pipeline_schema());
  const params::Params dynamics = params::Params::parse(
      kParams, "t.yaml", {"relax.rule=rest", "relax.method=dynamics"}, products::pipeline_schema());
  const params::Params fire = params::Params::parse(
      kParams, "t.yaml", {"relax.rule=rest", "relax.method=fire"}, products::pipeline_schema());
  const params::Params fire_dt = params::Params::parse(
      kParams, "t.yaml", {"relax.rule=rest", "relax.method=fire", "relax.fire_dt_max=0.1"},
      products::pipeline_schema());
  // The dynamics is the method every key was made under: naming it changes nothing.
  EXPECT_EQ(compress_key(base, 0.01, kGenerate).key(), compress_key(dynamics, 0.01, kGenerate).key());
  EXPECT_EQ(generate_key(base, 1).key(), generate_key(dynamics, 1).key());
  // FIRE is another compression and another gas; its step size is part of it.
  EXPECT_NE(compress_key(base, 0.01, kGenerate).key(), compress_key(fire, 0.01, kGenerate).key());
  EXPECT_NE(generate_key(base, 1).key(), generate_key(fire, 1).key());
  EXPECT_NE(compress_key(fire, 0.01, kGenerate).key(), compress_key(fire_dt, 0.01, kGenerate).key());
  EXPECT_NE(generate_key(fire, 1).key(), generate_key(fire_dt, 1).key());
  // What the relaxation of each stage reads is in its key.
  (void)compress_relax_settings(fire);
  EXPECT_TRUE(unkeyed_reads(fire, compress_key(fire, 0.01, kGenerate).params).empty());
  const params::Params fire_generate = params::Params::parse(
      kParams, "t.yaml", {"relax.rule=rest", "relax.method=fire"}, products::pipeline_schema());
  (void)generate_relax_settings(fire_generate);
  EXPECT_TRUE(unkeyed_reads(fire_generate, generate_key(fire_generate, 1).params).empty());
  const params::Params dynamics_generate =
      params::Params::parse(kParams, "t.yaml", {"relax.rule=rest"}, products::pipeline_schema());
  (void)generate_relax_settings(dynamics_generate);
  EXPECT_TRUE(unkeyed_reads(dynamics_generate, generate_key(dynamics_generate, 1).params).empty())
      << "the dynamics' gas reads no rule";
}

// Refused where the params are loaded (params/PipelineRules.cpp), by plan and every stage alike.
TEST(KeyedReads, FireUnderTheColdRuleIsRefusedNamingBothKeysAndWhereTheyCameFrom) {
  try {
    (void)params::Params::parse(kParams, "t.yaml", {"relax.method=fire"},
                                products::pipeline_schema());
    FAIL() << "expected ParamError";
  } catch (const params::ParamError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("relax.rule = cold (default)"), std::string::npos) << what;
    EXPECT_NE(what.find("relax.method = fire (--set relax.method=fire)"), std::string::npos) << what;
  }
}

// Issue 40: under the rule of rest without a coarse schedule, compress.fine_above is not read,
// yet it was keyed: the same compression under two keys. It is keyed only with a schedule.
TEST(KeyedReads, FineAboveIsKeyedOnlyWithACoarseSchedule) {
  const auto keyed = [](const std::vector<std::string>& sets) {
    const params::Params p =
        params::Params::parse(kParams, "t.yaml", sets, products::pipeline_schema());
    return compress_key(p, 0.01, kGenerate).params["compress"]["fine_above"].IsDefined();
  };
  EXPECT_FALSE(keyed({}));
  EXPECT_FALSE(keyed({"relax.rule=rest"}));
  EXPECT_TRUE(keyed({"relax.rule=rest", "compress.coarse_delta_phi=1e-3"}));
}

TEST(KeyedReads, AStageThatReadsAParamItsKeyLeavesOutPublishesNothing) {
  test_support::TempDir dir;
  const params::Params p =
      params::Params::parse(kParams, "t.yaml", {}, products::pipeline_schema());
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
