// The finite-size chains of plan (issue 14) on the smoke preset with --set overrides: each other
// N gets its own generate -> compress -> linear -> find_phic -> fit_g0_dz, keyed by the params
// with generate.N overridden (and nothing else), the preset's own jobs keep their keys, and
// the finite_size product names every N's fit and samples. Bad finite_size values are refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dag/Plan.h"
#include "params/Params.h"
#include "pipeline/cli/StageKeys.h"
#include "pipeline/files/Manifest.h"
#include "products/Registry.h"

namespace fj::dag {
namespace {

const std::string kSmoke = std::string(FJ_SOURCE_DIR) + "/params/smoke.yaml";
const std::vector<std::string> kStatic = {"find_phic.method=static", "fit.g_lin_method=static"};

Plan plan_with(std::vector<std::string> sets) {
  PlanPaths paths;
  paths.params = kSmoke;
  paths.root = "results-not-written";
  paths.sets = kStatic;
  paths.sets.insert(paths.sets.end(), sets.begin(), sets.end());
  return make_plan(paths);
}

const Product& product(const Plan& plan, const std::string& name) {
  for (const auto& p : plan.products)
    if (p.name == name) return p;
  throw std::runtime_error("no product " + name);
}

TEST(PlanFiniteSize, EachOtherNIsAChainKeyedByItsN) {
  const Plan plan = plan_with({"finite_size.N=[16, 32]", "finite_size.mu=[0.01]"});
  for (std::int64_t n : {16, 32}) {
    std::vector<std::string> sets = kStatic;
    sets.push_back("generate.N=" + std::to_string(n));
    const params::Params q = params::Params::load(kSmoke, sets, products::pipeline_schema());
    for (std::int64_t seed : {1, 2}) {
      const std::string key = pipeline::generate_key(q, seed).key();
      ASSERT_TRUE(plan.job_of_key.count(key)) << "N = " << n << " seed " << seed;
      const Job& j = plan.job(key);
      EXPECT_EQ(j.stage, "generate");
      EXPECT_EQ(j.sets, std::vector<std::string>{"generate.N=" + std::to_string(n)});
    }
  }
  const Product& f = product(plan, "finite_size");
  for (const std::string size : {"N64", "N16", "N32"}) {
    EXPECT_EQ(f.manifest.keys(size + ".g0").size(), 1u) << size;
    EXPECT_EQ(f.manifest.keys(size + ".phic").size(), 2u) << size;  // one mu, two samples
  }
  // The other N's fit reads its own chain: its find_phic are keyed with N overridden.
  const Job& fit16 = plan.job(f.manifest.keys("N16.g0").front());
  EXPECT_EQ(fit16.stage, "fit_g0_dz");
  for (const auto& k : f.manifest.keys("N16.phic"))
    EXPECT_NE(std::find(fit16.inputs.begin(), fit16.inputs.end(), k), fit16.inputs.end());
  EXPECT_EQ(plan.job(f.manifest.keys("N64.g0").front()).label, "fit_g0_dz");
  // The report reads the same groups (its finite-size table).
  const Product& report = product(plan, "report");
  for (const std::string size : {"N64", "N16", "N32"}) {
    EXPECT_EQ(report.manifest.keys("finite_size." + size + ".g0"), f.manifest.keys(size + ".g0"));
    EXPECT_EQ(report.manifest.keys("finite_size." + size + ".phic"), f.manifest.keys(size + ".phic"));
  }
}

TEST(PlanFiniteSize, OtherNsRunTheFirstFiniteSizeSamplesSeedsAndThePresetsNAll) {
  const Plan plan = plan_with({"finite_size.N=[16]", "finite_size.mu=[0.01]", "finite_size.samples=1",
                               "report.t_relax_N=16"});
  const Product& f = product(plan, "finite_size");
  EXPECT_EQ(f.manifest.keys("N64.phic").size(), 2u);  // the preset's N: both seeds
  EXPECT_EQ(f.manifest.keys("N16.phic").size(), 1u);  // the other N: seed 1 only
  std::vector<std::string> sets = kStatic;
  sets.push_back("generate.N=16");
  const params::Params q = params::Params::load(kSmoke, sets, products::pipeline_schema());
  EXPECT_TRUE(plan.job_of_key.count(pipeline::generate_key(q, 1).key()));
  EXPECT_FALSE(plan.job_of_key.count(pipeline::generate_key(q, 2).key()));
  // The protocol table at N = 16 compares the same one sample under each rule.
  const Product& report = product(plan, "report");
  const auto trelax = report.manifest.keys("trelax.phic");
  EXPECT_FALSE(trelax.empty());
  for (const auto& k : trelax) EXPECT_EQ(plan.job(k).label.find("seed=2"), std::string::npos) << plan.job(k).label;
}

TEST(PlanFiniteSize, AGroupNamesItsNOrNothing) {
  EXPECT_EQ(pipeline::finite_size_of_group("N4000.g0"), 4000);
  EXPECT_EQ(pipeline::finite_size_of_group("N500.phic"), 500);
  for (const char* other : {"S5.phic", "N.g0", "Nx1.g0", "N4000", "N4000.", "N-4.g0", ""})
    EXPECT_FALSE(pipeline::finite_size_of_group(other)) << other;
}

TEST(PlanFiniteSize, ThePresetsOwnJobsKeepTheirKeys) {
  const Plan without = plan_with({});
  const Plan with = plan_with({"finite_size.N=[16]", "finite_size.mu=[0.01]"});
  for (const Job& j : without.jobs) EXPECT_TRUE(with.job_of_key.count(j.key)) << j.label;
  EXPECT_GT(with.jobs.size(), without.jobs.size());
  for (const auto& p : without.products) EXPECT_NE(p.name, "finite_size");
}

TEST(PlanFiniteSize, BadValuesAreRefusedNamingTheKey) {
  const auto error = [](std::vector<std::string> sets) -> std::string {
    try {
      plan_with(sets);
    } catch (const params::ParamError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error({"finite_size.N=[17]"}).find("not even"), std::string::npos);
  EXPECT_NE(error({"finite_size.N=[64]", "finite_size.mu=[0.01]"}).find("is the preset's generate.N"), std::string::npos);
  EXPECT_NE(error({"finite_size.N=[16]", "finite_size.mu=[0.0]"}).find("finite_size.mu"),
            std::string::npos);
  PlanPaths dynamic;
  dynamic.params = kSmoke;
  dynamic.sets = {"finite_size.N=[16]", "finite_size.mu=[0.01]"};
  try {
    make_plan(dynamic);
    ADD_FAILURE() << "the dynamic method was accepted";
  } catch (const params::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("static method"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fj::dag
