// The report's protocol comparison in the plan (SPEC §4): find_phic after compressions with each
// report.t_relax_min, the rule of rest at other tolerances and FIRE, at each report.t_relax_mu
// ([]: every figures.fig5.mu), group trelax.phic; and the protocol figure over the same chains.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dag/Cost.h"
#include "dag/Plan.h"
#include "params/Params.h"
#include "products/Registry.h"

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

// smoke's own FIRE variant (report.fire_*) off, for the tests that count the other variants.
std::vector<std::string> without_fire(std::vector<std::string> sets) {
  sets.insert(sets.end(), {"report.fire_force_tol=[]", "report.fire_P_floor=[]"});
  return sets;
}

std::size_t trelax_runs(const Plan& plan) {
  for (const auto& p : plan.products)
    if (p.name == "report") return p.manifest.keys("trelax.phic").size();
  throw std::runtime_error("no report product");
}

TEST(PlanProtocol, TheComparisonRunsAtTheChosenMu) {
  // t_relax_min only (smoke's FIRE pair off): one variant.
  const std::vector<std::string> two_mu = without_fire({"figures.fig5.mu=[0.01, 0.02]"});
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
  const Plan plan = plan_with(without_fire(base));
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
  const Plan rest = plan_with(without_fire({"figures.fig5.mu=[0.01]", "report.t_relax_min=[20.0]",
                                            "relax.rule=rest"}));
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
  const params::Params cold = params::Params::load(kSmoke, {}, products::pipeline_schema());
  const params::Params rest =
      params::Params::load(kSmoke, {"relax.rule=rest"}, products::pipeline_schema());
  const params::Params rest_longer = params::Params::load(
      kSmoke, {"relax.rule=rest", "relax.t_relax_min=50"}, products::pipeline_schema());
  EXPECT_EQ(compress_steps(rest, 0.01), compress_steps(rest_longer, 0.01));
  EXPECT_NE(compress_steps(cold, 0.01), compress_steps(rest, 0.01));
  EXPECT_GT(compress_steps(rest, 1.0), compress_steps(rest, 0.01)) << "measured: mu = 1 relaxes longer";
  EXPECT_LT(compress_steps(cold, 0.01),
            compress_steps(
                params::Params::load(kSmoke, {"relax.t_relax_min=50"}, products::pipeline_schema()),
                0.01));
}

TEST(PlanProtocol, TheRuleOfRestsCostAtN4000IsTheMeasuredCompression) {
  // The model's constants are the measurements: n4000's compressions under the rule
  // (docs/rest.md, "Cost") relaxed 537026 tau (mu = 0.01) and 399752 tau (mu = 1) over 1200
  // steps of 4000 disks at dt = 0.05; the N = 1000 ones 128 and 216 tau a step.
  const params::Params n4000 =
      params::Params::load(std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml", {"relax.rule=rest"},
                           products::pipeline_schema());
  EXPECT_NEAR(compress_steps(n4000, 0.01) / (4000.0 * 537026.0 / 0.05), 1.0, 0.01);
  EXPECT_NEAR(compress_steps(n4000, 1.0) / (4000.0 * 399752.0 / 0.05), 1.0, 0.01);
  const params::Params n1000 =
      params::Params::load(std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml",
                           {"relax.rule=rest", "generate.N=1000"}, products::pipeline_schema());
  EXPECT_NEAR(compress_steps(n1000, 0.01) / (1000.0 * 1200 * 128.0 / 0.05), 1.0, 0.01);
  EXPECT_NEAR(compress_steps(n1000, 1.0) / (1000.0 * 1200 * 216.0 / 0.05), 1.0, 0.01);
}

TEST(PlanProtocol, ACompressionUnderTheRuleIsTimedAtItsMeasuredStepRate) {
  // The rule tests the static forces every t_check tau, which the benchmark's shear does not:
  // its compressions ran at 0.82-0.84 of measure_throughput's rate (JobCost.cpp). A cold
  // compression, and every other job, is timed at the benchmark's rate.
  // (The report's protocol table compresses under the cold rule too, as a variant.)
  Plan plan = plan_with({"relax.rule=rest"});
  std::size_t rest = 0, cold = 0;
  for (const Job& j : plan.jobs) {
    const bool cold_variant =
        std::find(j.sets.begin(), j.sets.end(), "relax.rule=cold") != j.sets.end();
    if (j.stage == "compress" && !cold_variant) {
      ++rest;
      EXPECT_NEAR(j.step_rate, 0.83, 1e-12) << j.label;
      EXPECT_DOUBLE_EQ(job_seconds(j, 1e7), j.particle_steps / (0.83e7)) << j.label;
    } else {
      cold += j.stage == "compress";
      EXPECT_EQ(j.step_rate, 1.0) << j.label;
    }
  }
  EXPECT_GT(rest, 0u);
  EXPECT_GT(cold, 0u);
  for (const Job& j : plan_with({"relax.rule=cold"}).jobs) {
    if (j.stage == "compress") {
      // smoke's FIRE variant relaxes under the rule of rest: its iterations test it too
      EXPECT_EQ(j.step_rate, has(j.sets, "relax.rule=rest") ? 0.83 : 1.0) << j.label;
    }
  }
}

TEST(PlanProtocol, TheRuleOfRestsStaticSolvesCostHalfTheColdRules) {
  // n4000's seed 1 under the rule: linear over 607 saved states took 40 and 78 CPU s at
  // mu = 0.01 and 1, about half the cold rule's solves (docs/rest.md, "Cost").
  const std::string file = std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml";
  const params::Params cold = params::Params::load(
      file, {"relax.rule=cold", "relax.t_relax_min=20"}, products::pipeline_schema());
  const params::Params rest =
      params::Params::load(file, {"relax.rule=rest"}, products::pipeline_schema());
  for (double mu : {0.01, 1.0})
    EXPECT_DOUBLE_EQ(linear_seconds(rest, mu), 0.5 * linear_seconds(cold, mu)) << "mu = " << mu;
}

// report.fire_force_tol / fire_P_floor: the rule of rest by FIRE, each pair a chain of its own
// from the generate on (FIRE changes the generate's key too, pipeline::generate_key), beside the
// rule of rest by the dynamics at the same tolerances, whose chain shares the preset's generate.
TEST(PlanProtocol, FireVariantsAreChainsOfTheirOwnFromTheGenerateOn) {
  const std::vector<std::string> base = {
      "figures.fig5.mu=[0.01]", "report.t_relax_min=[]", "report.rest_force_tol=[1.0e-3]",
      "report.rest_P_floor=[1.0e-8]", "report.fire_force_tol=[1.0e-3]",
      "report.fire_P_floor=[1.0e-8]"};
  const Plan plan = plan_with(base);
  const auto jobs = trelax_compressions(plan);
  ASSERT_EQ(jobs.size(), 4u);  // (rest, fire) x 2 samples
  std::vector<const Job*> fire, rest;
  for (const Job* j : jobs) (has(j->sets, "relax.method=fire") ? fire : rest).push_back(j);
  ASSERT_EQ(fire.size(), 2u);
  ASSERT_EQ(rest.size(), 2u);
  // The preset's own generate, of the dynamics: the rest chains start from it.
  std::set<std::string> preset_generates;
  for (const Job& j : plan.jobs)
    if (j.stage == "generate" && j.sets.empty()) preset_generates.insert(j.key);
  ASSERT_EQ(preset_generates.size(), 2u);
  const std::vector<std::string> fire_sets = {"relax.method=fire", "relax.rule=rest",
                                              "relax.force_tol=1e-03", "relax.P_floor=1e-08"};
  for (std::size_t k = 0; k < 2; ++k) {
    const Job& f = *fire[k];
    const Job& r = *rest[k];
    EXPECT_NE(f.key, r.key) << "FIRE and the dynamics at the same tolerances: two compressions";
    EXPECT_FALSE(has(r.sets, "relax.method=fire")) << r.label;
    EXPECT_NE(f.label.find("fire 0.001/1e-08"), std::string::npos) << f.label;
    EXPECT_NE(r.label.find("rest 0.001/1e-08"), std::string::npos) << r.label;
    const Job& fg = job_of(plan, f.inputs.at(0));
    const Job& rg = job_of(plan, r.inputs.at(0));
    ASSERT_EQ(fg.stage, "generate");
    EXPECT_TRUE(preset_generates.count(rg.key)) << "the rule of rest by the dynamics: the preset's gas";
    EXPECT_FALSE(preset_generates.count(fg.key)) << "FIRE's generate has a key of its own";
    EXPECT_NE(fg.label.find("fire 0.001/1e-08"), std::string::npos) << fg.label;
    // Every key of the chain, the generate too, is made with the FIRE settings.
    for (const std::string& set : fire_sets) {
      EXPECT_TRUE(has(f.sets, set)) << set << " " << f.label;
      EXPECT_TRUE(has(fg.sets, set)) << set << " " << fg.label;
    }
    EXPECT_LT(fg.particle_steps, 0.01 * rg.particle_steps) << "FIRE's generate is nearly free";
  }
  for (const auto& p : plan.products)
    if (p.name == "report")
      for (const std::string& k : p.manifest.keys("trelax.phic")) {
        const Job& fp = job_of(plan, k);
        if (has(job_of(plan, fp.inputs.at(0)).sets, "relax.method=fire")) {
          EXPECT_TRUE(has(fp.sets, "relax.method=fire")) << fp.label;
        }
      }
  auto unpaired = base;
  unpaired.back() = "report.fire_P_floor=[1.0e-8, 1.0e-7]";
  try {
    plan_with(unpaired);
    FAIL() << "accepted unpaired FIRE tolerances";
  } catch (const params::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("report.fire_P_floor"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("report.fire_force_tol"), std::string::npos) << e.what();
  }
}

// The protocol figure holds the preset's own chains (S5's) and the report's variants, each
// find_phic with its compression, and the report carries them under protocol.*.
TEST(PlanProtocol, TheProtocolFigureHoldsThePresetsChainsAndTheVariants) {
  const Plan plan = plan_with({"figures.fig5.mu=[0.01]"});  // smoke: t_relax_min 2 and FIRE
  const Product* figure = nullptr;
  const Product* report = nullptr;
  for (const auto& p : plan.products) {
    if (p.name == "protocol") figure = &p;
    if (p.name == "report") report = &p;
  }
  ASSERT_NE(figure, nullptr);
  ASSERT_NE(report, nullptr);
  EXPECT_EQ(figure->manifest.keys("phic"), report->manifest.keys("S5.phic"));
  EXPECT_EQ(figure->manifest.keys("trelax.phic"), report->manifest.keys("trelax.phic"));
  ASSERT_EQ(figure->manifest.keys("trelax.phic").size(), 4u);  // (cold 2 tau, FIRE) x 2 samples
  std::set<std::string> compressions;
  for (const auto& k : figure->manifest.keys("compress")) compressions.insert(k);
  for (const char* group : {"phic", "trelax.phic"})
    for (const auto& k : figure->manifest.keys(group))
      EXPECT_TRUE(compressions.count(job_of(plan, k).inputs.at(0))) << group << " " << k;
  EXPECT_EQ(compressions.size(), 6u);
  for (const char* group : {"phic", "trelax.phic", "compress"})
    EXPECT_EQ(report->manifest.keys(std::string("protocol.") + group), figure->manifest.keys(group));
}

TEST(PlanProtocol, FireCostsItsMeasuredIterationsPerStep) {
  // The measured tau (iterations x dt) per compression step (JobCost.cpp): 64 and 165 at
  // N = 1000, 75.1 and 204.7 at N = 4000 (mu = 0.01 and 1); the rule's step rate.
  const std::string file = std::string(FJ_SOURCE_DIR) + "/params/n4000.yaml";
  const std::vector<std::string> fire = {"relax.method=fire", "relax.rule=rest"};
  auto at_n = [&](int n) {
    auto sets = fire;
    sets.push_back("generate.N=" + std::to_string(n));
    return params::Params::load(file, sets, products::pipeline_schema());
  };
  const double per_step = 1200.0 / 0.05;  // n4000: 1200 steps, dt = 0.05
  EXPECT_NEAR(compress_steps(at_n(1000), 0.01) / (1000.0 * per_step * 64.0), 1.0, 1e-9);
  EXPECT_NEAR(compress_steps(at_n(1000), 1.0) / (1000.0 * per_step * 165.0), 1.0, 1e-9);
  const params::Params rest =
      params::Params::load(file, {"relax.rule=rest"}, products::pipeline_schema());
  const params::Params fire4000 = params::Params::load(file, fire, products::pipeline_schema());
  EXPECT_NEAR(compress_steps(fire4000, 0.01) / (4000.0 * per_step * 75.1), 1.0, 0.01)
      << "the N = 4000 compression it was fitted to";
  EXPECT_NEAR(compress_steps(fire4000, 1.0) / (4000.0 * per_step * 204.7), 1.0, 0.01);
  EXPECT_LT(compress_steps(fire4000, 0.01), compress_steps(rest, 0.01) / 5.0)
      << "FIRE's steps are the cheap ones below phi_c";
  EXPECT_EQ(compress_step_rate(fire4000), compress_step_rate(rest));
  // FIRE iterates at least t_relax_min / dt a step (its min_time), as quick's 100 tau asks.
  auto slow = fire;
  slow.insert(slow.end(), {"generate.N=1000", "relax.t_relax_min=100"});
  EXPECT_NEAR(compress_steps(params::Params::load(file, slow, products::pipeline_schema()), 0.01) /
                  (1000.0 * 1200 * 100.0 / 0.05),
              1.0, 1e-9);
  EXPECT_DOUBLE_EQ(generate_steps(at_n(1000)), 1000.0 * 1500.0);  // 0.05 s measured
}

// report.t_relax_N: the old rule compared at a finite-size N, beside that N's chain under the
// preset's rule (the finite-size table's own compressions, not run twice).
TEST(PlanProtocol, AtAFiniteSizeNTheComparisonIsThatNsChains) {
  const std::vector<std::string> sets = {
      "figures.fig5.mu=[0.01]", "report.t_relax_min=[20.0]", "relax.rule=rest",
      "find_phic.method=static", "fit.g_lin_method=static", "finite_size.N=[16]",
      "finite_size.mu=[0.01]", "report.t_relax_N=16"};
  const Plan plan = plan_with(without_fire(sets));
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
  // The protocol figure stays at one N: its own chains are those of N = 16 too.
  for (const auto& p : plan.products)
    if (p.name == "protocol") {
      EXPECT_EQ(p.manifest.keys("phic").size(), 2u);
      EXPECT_EQ(p.manifest.keys("trelax.phic").size(), 2u);
      for (const char* group : {"phic", "trelax.phic"})
        for (const auto& k : p.manifest.keys(group)) {
          EXPECT_TRUE(has(job_of(plan, k).sets, "generate.N=16")) << group << " " << k;
          EXPECT_TRUE(report_trelax.count(k)) << group << " " << k;
        }
    }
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

// Issue 40: plan accepted a coarse step off the fine grid and a step cap below t_relax_min;
// make figures then stored generate, and only compress (or its relaxation) stopped, blaming the
// params file. Plan loads params as every stage does, with the rules between keys.
TEST(PlanProtocol, PlanRefusesWhatAStageWouldRefuseNamingWhereTheValueCameFrom) {
  const auto refusal = [](const std::vector<std::string>& sets) {
    try {
      plan_with(sets);
    } catch (const params::ParamError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refusal({"relax.rule=rest", "compress.coarse_delta_phi=3.0e-3"})
                .rfind("--set compress.coarse_delta_phi=3.0e-3: compress.coarse_delta_phi = 0.003", 0),
            0u);
  EXPECT_EQ(refusal({"relax.rule=rest", "relax.max_steps=1"})
                .rfind("--set relax.max_steps=1: relax.max_steps = 1 (--set relax.max_steps=1) is "
                       "fewer than the 2000 steps of relax.t_verify = 100 (default)",
                       0),
            0u)
      << refusal({"relax.rule=rest", "relax.max_steps=1"});
  EXPECT_EQ(refusal({"relax.force_tol=0.5"}).rfind("--set relax.force_tol=0.5: relax.force_tol is read only", 0), 0u);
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
