// The report's protocol comparison in the plan (SPEC §4): find_phic after compressions with each
// report.t_relax_min, at each report.t_relax_mu ([]: every figures.fig5.mu), group trelax.phic.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dag/Cost.h"
#include "dag/Plan.h"
#include "params/Params.h"

namespace fj::dag {
namespace {

const std::string kSmoke = std::string(FJ_SOURCE_DIR) + "/params/smoke.yaml";

Plan plan_with(std::vector<std::string> sets) {
  PlanPaths paths;
  paths.params = kSmoke;
  paths.root = "results-not-written";
  paths.sets = std::move(sets);
  return make_plan(paths);
}

std::size_t trelax_runs(const Plan& plan) {
  for (const auto& p : plan.products)
    if (p.name == "report") return p.manifest.keys("trelax.phic").size();
  throw std::runtime_error("no report product");
}

TEST(PlanProtocol, TheComparisonRunsAtTheChosenMu) {
  const std::vector<std::string> two_mu = {"figures.fig5.mu=[0.01, 0.02]"};
  EXPECT_EQ(trelax_runs(plan_with(two_mu)), 4u);  // [] (default): 2 mu x 2 samples
  auto one = two_mu;
  one.push_back("report.t_relax_mu=[0.02]");
  EXPECT_EQ(trelax_runs(plan_with(one)), 2u);
  auto none = two_mu;
  none.push_back("report.t_relax_min=[]");
  EXPECT_EQ(trelax_runs(plan_with(none)), 0u);
}

const Job& job_of(const Plan& plan, const std::string& key) {
  for (const Job& j : plan.jobs)
    if (j.key == key) return j;
  throw std::runtime_error("no job " + key);
}

// The compress job under a find_phic of trelax.phic.
std::vector<const Job*> trelax_compressions(const Plan& plan) {
  std::vector<const Job*> out;
  for (const auto& p : plan.products)
    if (p.name == "report")
      for (const std::string& k : p.manifest.keys("trelax.phic"))
        out.push_back(&job_of(plan, job_of(plan, k).inputs.at(0)));
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(PlanProtocol, TheRuleOfRestAtOtherTolerancesJoinsTheComparison) {
  const std::vector<std::string> base = {"figures.fig5.mu=[0.01]", "report.t_relax_min=[]",
                                         "report.rest_force_tol=[1.0e-2, 1.0e-3]",
                                         "report.rest_P_floor=[1.0e-7, 1.0e-8]"};
  const Plan plan = plan_with(base);
  const auto jobs = trelax_compressions(plan);
  ASSERT_EQ(jobs.size(), 4u);  // 2 tolerances x 2 samples
  std::set<std::string> keys;
  for (const Job* j : jobs) {
    EXPECT_TRUE(has(j->sets, "relax.rule=rest"));
    keys.insert(j->key);
  }
  EXPECT_EQ(keys.size(), 4u) << "each tolerance names its own compressions";
  const auto starts = [](const Job* j, const std::string& prefix) {
    return std::count_if(j->sets.begin(), j->sets.end(),
                         [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
  };
  EXPECT_EQ(starts(jobs[0], "relax.force_tol="), 1);
  EXPECT_EQ(starts(jobs[0], "relax.P_floor="), 1);
  auto unpaired = base;
  unpaired.back() = "report.rest_P_floor=[1.0e-7]";
  EXPECT_THROW(plan_with(unpaired), params::ParamError);
}

TEST(PlanProtocol, BesideARestPresetTheTRelaxMinRowsAreTheColdRule) {
  const Plan cold = plan_with({"figures.fig5.mu=[0.01]", "report.t_relax_min=[20.0]"});
  for (const Job* j : trelax_compressions(cold))
    EXPECT_FALSE(has(j->sets, "relax.rule=cold")) << "a cold preset's keys and rules unchanged";
  const Plan rest = plan_with({"figures.fig5.mu=[0.01]", "report.t_relax_min=[20.0]",
                               "relax.rule=rest"});
  const auto jobs = trelax_compressions(rest);
  ASSERT_EQ(jobs.size(), 2u);
  for (const Job* j : jobs) EXPECT_TRUE(has(j->sets, "relax.rule=cold"));
}

TEST(PlanProtocol, AJobsOwnSetTakesThePlaceOfTheUsersForTheSameKey) {
  // A key is given once on a stage's command line (params refuses it twice): the chain's
  // variant value replaces the user's --set of that key, and the rest keep their order.
  EXPECT_EQ(stage_sets({"relax.rule=rest", "generate.N=64"}, {"relax.rule=cold", "relax.t_relax_min=20"}),
            (std::vector<std::string>{"generate.N=64", "relax.rule=cold", "relax.t_relax_min=20"}));
  EXPECT_EQ(stage_sets({"generate.N=64"}, {}), (std::vector<std::string>{"generate.N=64"}));
}

TEST(PlanProtocol, TheRuleOfRestCostsItsMeasuredRelaxationNotTRelaxMin) {
  const params::Params cold = params::Params::load(kSmoke);
  const params::Params rest = params::Params::load(kSmoke, {"relax.rule=rest"});
  const params::Params rest_longer =
      params::Params::load(kSmoke, {"relax.rule=rest", "relax.t_relax_min=50"});
  EXPECT_EQ(compress_steps(rest, 0.01), compress_steps(rest_longer, 0.01));
  EXPECT_NE(compress_steps(cold, 0.01), compress_steps(rest, 0.01));
  EXPECT_GT(compress_steps(rest, 1.0), compress_steps(rest, 0.01)) << "measured: mu = 1 relaxes longer";
  EXPECT_LT(compress_steps(cold, 0.01),
            compress_steps(params::Params::load(kSmoke, {"relax.t_relax_min=50"}), 0.01));
}

TEST(PlanProtocol, TheRuleOfRestsCostAtN4000IsTheMeasuredCompression) {
  // The model's constants are the measurements: n4000's compressions under the rule
  // (docs/rest.md, "Cost") relaxed 537026 tau (mu = 0.01) and 399752 tau (mu = 1) over 1200
  // steps of 4000 disks at dt = 0.05; the N = 1000 ones 128 and 216 tau a step.
  const params::Params n4000 = params::Params::load(
      std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml", {"relax.rule=rest"});
  EXPECT_NEAR(compress_steps(n4000, 0.01) / (4000.0 * 537026.0 / 0.05), 1.0, 0.01);
  EXPECT_NEAR(compress_steps(n4000, 1.0) / (4000.0 * 399752.0 / 0.05), 1.0, 0.01);
  const params::Params n1000 = params::Params::load(
      std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml", {"relax.rule=rest", "generate.N=1000"});
  EXPECT_NEAR(compress_steps(n1000, 0.01) / (1000.0 * 1200 * 128.0 / 0.05), 1.0, 0.01);
  EXPECT_NEAR(compress_steps(n1000, 1.0) / (1000.0 * 1200 * 216.0 / 0.05), 1.0, 0.01);
}

TEST(PlanProtocol, ACompressionUnderTheRuleIsTimedAtItsMeasuredStepRate) {
  // The rule tests the static forces every t_check tau, which the benchmark's shear does not:
  // its compressions ran at 0.75-0.80 of measure_throughput's rate (JobCost.cpp). A cold
  // compression, and every other job, is timed at the benchmark's rate.
  // (The report's protocol table compresses under the cold rule too, as a variant.)
  Plan plan = plan_with({"relax.rule=rest"});
  std::size_t rest = 0, cold = 0;
  for (const Job& j : plan.jobs) {
    const bool cold_variant =
        std::find(j.sets.begin(), j.sets.end(), "relax.rule=cold") != j.sets.end();
    if (j.stage == "compress" && !cold_variant) {
      ++rest;
      EXPECT_NEAR(j.step_rate, 0.77, 1e-12) << j.label;
      EXPECT_DOUBLE_EQ(job_seconds(j, 1e7), j.particle_steps / (0.77e7)) << j.label;
    } else {
      cold += j.stage == "compress";
      EXPECT_EQ(j.step_rate, 1.0) << j.label;
    }
  }
  EXPECT_GT(rest, 0u);
  EXPECT_GT(cold, 0u);
  for (const Job& j : plan_with({"relax.rule=cold"}).jobs) {
    if (j.stage == "compress") {
      EXPECT_EQ(j.step_rate, 1.0) << j.label;
    }
  }
}

TEST(PlanProtocol, TheRuleOfRestsStaticSolvesCostHalfTheColdRules) {
  // n4000's seed 1 under the rule: linear over 607 saved states took 40 and 78 CPU s at
  // mu = 0.01 and 1, about half the cold rule's solves (docs/rest.md, "Cost").
  const std::string file = std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml";
  const params::Params cold = params::Params::load(file, {"relax.rule=cold", "relax.t_relax_min=20"});
  const params::Params rest = params::Params::load(file, {"relax.rule=rest"});
  for (double mu : {0.01, 1.0})
    EXPECT_DOUBLE_EQ(linear_seconds(rest, mu), 0.5 * linear_seconds(cold, mu)) << "mu = " << mu;
}

// report.t_relax_N: the old rule compared at a finite-size N, beside that N's chain under the
// preset's rule (the finite-size table's own compressions, not run twice).
TEST(PlanProtocol, AtAFiniteSizeNTheComparisonIsThatNsChains) {
  const std::vector<std::string> sets = {
      "figures.fig5.mu=[0.01]", "report.t_relax_min=[20.0]", "relax.rule=rest",
      "find_phic.method=static", "fit.g_lin_method=static", "finite_size.N=[16]",
      "finite_size.mu=[0.01]", "report.t_relax_N=16"};
  const Plan plan = plan_with(sets);
  const auto jobs = trelax_compressions(plan);
  ASSERT_EQ(jobs.size(), 4u);  // (the preset's rule, the cold rule) x 2 samples
  std::size_t cold = 0;
  for (const Job* j : jobs) {
    EXPECT_TRUE(has(j->sets, "generate.N=16")) << j->label;
    cold += has(j->sets, "relax.rule=cold");
  }
  EXPECT_EQ(cold, 2u);
  std::set<std::string> finite_size;
  for (const auto& p : plan.products)
    if (p.name == "finite_size")
      for (const auto& in : p.manifest.inputs) finite_size.insert(in.key);
  std::set<std::string> report_trelax;
  for (const auto& p : plan.products)
    if (p.name == "report")
      for (const auto& k : p.manifest.keys("trelax.phic")) report_trelax.insert(k);
  std::size_t shared = 0;
  for (const auto& k : report_trelax) shared += finite_size.count(k);
  EXPECT_EQ(shared, 2u) << "the preset's rule at N = 16 is the finite-size chain's find_phic";
  // No compression at the preset's N under the cold rule.
  for (const Job& j : plan.jobs) {
    if (j.stage != "compress") continue;
    EXPECT_FALSE(has(j.sets, "relax.rule=cold") && !has(j.sets, "generate.N=16")) << j.label;
  }

  auto elsewhere = sets;
  elsewhere.back() = "report.t_relax_N=32";
  try {
    plan_with(elsewhere);
    FAIL() << "accepted an N without its finite-size chain";
  } catch (const params::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("report.t_relax_N"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("finite_size.N"), std::string::npos) << e.what();
  }
}

TEST(PlanProtocol, AMuOutsideFig5IsRefusedNamingTheKey) {
  try {
    plan_with({"report.t_relax_mu=[0.0]"});
    FAIL() << "accepted a mu that Fig 5 does not have";
  } catch (const params::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("report.t_relax_mu"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fj::dag
