// The wall-clock bounds of `make cost CORES=n` (src/dag/CriticalPath.h) on plans made by hand,
// whose longest chains and work are known by inspection.

#include <gtest/gtest.h>

#include <fstream>

#include "common/TempDir.h"
#include "dag/Cost.h"
#include "dag/CriticalPath.h"
#include "dag/Plan.h"
#include "products/Registry.h"

namespace {

using fj::dag::CriticalPath;
using fj::dag::Job;
using fj::dag::Plan;

// A job of `seconds` at 1 particle-step per second, reading `inputs`.
void add(Plan& plan, const std::string& key, double seconds, std::vector<std::string> inputs = {}) {
  Job j;
  j.stage = "shear";
  j.key = std::string(64 - key.size(), '0') + key;
  for (auto& in : inputs) in = std::string(64 - in.size(), '0') + in;
  j.inputs = std::move(inputs);
  j.label = "job " + key;
  j.particle_steps = seconds;
  plan.job_of_key[j.key] = plan.jobs.size();
  plan.jobs.push_back(j);
}

// a (10) -> b (5) -> d (1)
// a (10) -> c (20) -> d      longest chain a, c, d: 31 s; work 36 s
// e (3)                      alone
Plan diamond(const std::filesystem::path& root) {
  Plan p;
  p.paths.root = root;
  add(p, "a", 10);
  add(p, "b", 5, {"a"});
  add(p, "c", 20, {"a"});
  add(p, "d", 1, {"b", "c"});
  add(p, "e", 3);
  return p;
}

TEST(CriticalPath, IsTheLongestChainOfInputs) {
  fj::test_support::TempDir tmp;
  const Plan p = diamond(tmp.root());
  const CriticalPath c = fj::dag::critical_path(p, 1.0);
  EXPECT_DOUBLE_EQ(c.path_seconds, 31.0);
  EXPECT_DOUBLE_EQ(c.work_seconds, 39.0);
  EXPECT_EQ(c.chain, (std::vector<std::size_t>{0, 2, 3}));  // a, c, d
  // Durations come from job_seconds: twice the throughput, half the time.
  const CriticalPath fast = fj::dag::critical_path(p, 2.0);
  EXPECT_DOUBLE_EQ(fast.path_seconds, 15.5);
  EXPECT_DOUBLE_EQ(fast.work_seconds, 19.5);
  EXPECT_DOUBLE_EQ(fj::dag::job_seconds(p.jobs[2], 2.0), 10.0);
}

TEST(CriticalPath, StaticSolvesScaleAsTheEngineDoes) {
  // A linear job's solves were timed on a machine running the engine at
  // kSolveReferenceThroughput: there they take their seconds, on a machine twice as fast half.
  Job j;
  j.stage = "linear";
  j.particle_steps = 0.0;
  j.solve_seconds = 100.0;
  const double ref = fj::dag::kSolveReferenceThroughput;
  EXPECT_DOUBLE_EQ(fj::dag::job_seconds(j, ref), 100.0);
  EXPECT_DOUBLE_EQ(fj::dag::job_seconds(j, 2.0 * ref), 50.0);
  j.particle_steps = ref;  // one second of engine work beside them
  EXPECT_DOUBLE_EQ(fj::dag::job_seconds(j, ref), 101.0);
}

TEST(CriticalPath, BoundsTheWallClockAtACoreCount) {
  fj::test_support::TempDir tmp;
  const CriticalPath c = fj::dag::critical_path(diamond(tmp.root()), 1.0);
  // One core: the work, however the jobs are ordered.
  EXPECT_DOUBLE_EQ(fj::dag::wall_lower_bound(c, 1), 39.0);
  EXPECT_DOUBLE_EQ(fj::dag::greedy_upper_bound(c, 1), 39.0);
  // Two cores: the chain (31 s) is longer than the work per core (19.5 s); a greedy schedule
  // is within 19.5 + 31 / 2.
  EXPECT_DOUBLE_EQ(fj::dag::wall_lower_bound(c, 2), 31.0);
  EXPECT_DOUBLE_EQ(fj::dag::greedy_upper_bound(c, 2), 35.0);
  // Many cores: the chain.
  EXPECT_DOUBLE_EQ(fj::dag::wall_lower_bound(c, 512), 31.0);
  EXPECT_LT(fj::dag::greedy_upper_bound(c, 512), 31.0 + 39.0 / 512 + 1e-9);
}

// A job whose artifact is in the store costs nothing in what is still to run.
TEST(CriticalPath, StaleOnlyCountsWhatIsNotInTheStore) {
  fj::test_support::TempDir tmp;
  const Plan p = diamond(tmp.root());
  const auto c_file = p.artifact(p.jobs[2]);
  std::filesystem::create_directories(c_file.parent_path());
  std::ofstream(c_file) << "done";
  const CriticalPath all = fj::dag::critical_path(p, 1.0);
  const CriticalPath stale = fj::dag::critical_path(p, 1.0, true);
  EXPECT_DOUBLE_EQ(all.path_seconds, 31.0);
  EXPECT_DOUBLE_EQ(stale.work_seconds, 19.0);  // a, b, d, e
  EXPECT_DOUBLE_EQ(stale.path_seconds, 16.0);  // a, b, d
  EXPECT_EQ(stale.chain, (std::vector<std::size_t>{0, 1, 3}));
}

TEST(CriticalPath, ReportNamesTheBoundsAndTheChain) {
  fj::test_support::TempDir tmp;
  const std::string text = fj::dag::wall_clock_report(diamond(tmp.root()), 1.0 / 3600.0, 2);
  // At 1/3600 particle-steps per second a job of n particle-steps takes n hours.
  EXPECT_NE(text.find("wall clock on 2 core(s), one job per core: at least 31 h (longest chain "
                      "31 h, work / cores 19.5 h), at most 35 h with make -j2"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("longest chain (3 jobs): job a (10 h) -> job c (20 h) -> job d (1 h)"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("still to run"), std::string::npos) << text;  // nothing is done
  EXPECT_THROW(fj::dag::wall_clock_report(diamond(tmp.root()), 1.0, 0), std::invalid_argument);
}

TEST(CriticalPath, RefusesAPlanWithAJobBeforeItsInput) {
  fj::test_support::TempDir tmp;
  Plan p;
  p.paths.root = tmp.root();
  add(p, "b", 1, {"a"});
  add(p, "a", 1);
  EXPECT_THROW(fj::dag::critical_path(p, 1.0), std::logic_error);
}

}  // namespace

// One G point at the paper's omega = 1e-4 (issue 42): a shear's steps are cycles 2 pi / (omega dt)
// per disk, so at the rate that makes smoke's own point (N = 64, omega = 1e-2, 2 cycles,
// dt = 0.05) one CPU minute, the paper's point costs (4000 / 64) (1e-2 / 1e-4) = 6250 minutes
// at N = 4000 and a quarter of that at N = 1000.
TEST(Cost, APaperOmegaPointCostsItsStepsAtTheMeasuredRate) {
  const fj::params::Params smoke = fj::params::Params::load(
      std::string(FJ_SOURCE_DIR) + "/params/smoke.yaml", {}, fj::products::pipeline_schema());
  ASSERT_EQ(smoke.integer("generate.N"), 64);
  ASSERT_EQ(smoke.real("shear.omega"), 1e-2);
  ASSERT_EQ(smoke.integer("shear.cycles"), 2);
  ASSERT_EQ(smoke.real("integrator.dt"), 0.05);
  const double steps = 2 * 2 * 3.141592653589793 / (1e-2 * 0.05) * 64;
  const std::string text = fj::dag::paper_omega_report(smoke, steps / 60.0);
  EXPECT_NE(text.find("one G point (shear.cycles = 2): 1 CPU min at this preset's omega = 0.01, "
                      "N = 64; at the paper's omega = 1e-4: 6.25e+03 CPU min at N = 4000, "
                      "1.56e+03 at N = 1000"),
            std::string::npos)
      << text;
}
