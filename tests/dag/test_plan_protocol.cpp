// The report's protocol comparison in the plan (SPEC §4): find_phic after compressions with each
// report.t_relax_min, at each report.t_relax_mu ([]: every figures.fig5.mu), group trelax.phic.

#include <gtest/gtest.h>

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
