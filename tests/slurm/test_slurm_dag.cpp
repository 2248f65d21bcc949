// Issue 13 on a real Slurm: the figure DAG of the smoke preset on a one-node cluster started by
// this suite (OneNodeSlurm.h), the way a user runs it on a cluster: `sbatch
// scripts/slurm/figures.sbatch smoke` from the project folder, so that make runs inside the
// allocation and every stage is a job step (`srun --exclusive`). Against the same preset run by
// make without Slurm: the same keys and the same content hashes; the job, step and node in the
// provenance only. Then a second run that runs nothing, a step cancelled with scancel mid-run,
// and a LAUNCH that cannot run.
//
// The suite fails, loudly, when the cluster cannot start (no root, no slurm-wlm or munge): it
// never skips.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/DagRuns.h"
#include "slurm/OneNodeSlurm.h"
#include "store/Artifact.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace fj::test_support;
using namespace std::chrono_literals;
using nlohmann::json;

// What the developer's shell may hold must not reach this cluster's clients: an outer
// allocation (SLURM_JOB_ID, ...) or sbatch and srun defaults (SBATCH_PARTITION, ...).
void forget_outer_slurm() {
  std::vector<std::string> names;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string v = *e, name = v.substr(0, v.find('='));
    for (const char* prefix : {"SLURM_", "SLURMD_", "SBATCH_", "SALLOC_", "SRUN_"})
      if (name.rfind(prefix, 0) == 0) names.push_back(name);
  }
  for (const auto& n : names) unsetenv(n.c_str());
}

struct BatchJob {
  std::string id, submit_out;
  SlurmJobEnd end;
  fs::path output;  // the job's output file (the script's stdout: make's output too)
  std::string output_text() const { return read_text(output); }
};

std::string root_variables(const Root& r) {
  return "PARAMS=" + quote(r.params().string()) + " RESULTS=" + quote(r.results().string()) +
         " FIGDIR=" + quote(r.figures().string()) + " BUILD_DIR=" + quote(FJ_BUILD_DIR) +
         " NO_BUILD=1";
}

// The placement an artifact records, read back through the store.
fj::store::Placement placement_of(const Root& r, const std::string& stage, const std::string& key) {
  return fj::store::read_artifact(r.results() / "store" / stage / (key + ".h5"))
      .provenance.placement;
}

// run id -> its `started` event.
std::map<std::string, json> started_runs(const std::vector<json>& evs) {
  std::map<std::string, json> out;
  for (const auto& e : evs)
    if (e.value("type", "") == "started") out[e.value("run", "")] = e;
  return out;
}

std::set<std::string> ended_runs(const std::vector<json>& evs) {
  std::set<std::string> out;
  for (const auto& e : evs)
    if (e.value("type", "") == "finished" || e.value("type", "") == "failed")
      out.insert(e.value("run", ""));
  return out;
}

std::set<std::string> keys_of(const std::map<std::string, Job>& jobs) {
  std::set<std::string> out;
  for (const auto& [k, j] : jobs) out.insert(k);
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool has_temporary(const Root& r) {
  for (const auto& f : files_under(r.dir))
    if (f.filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

class SlurmDag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    forget_outer_slurm();
    dir_ = new TempDir;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      slurm_ = new OneNodeSlurm(dir_->path() / "slurm");
    } catch (const std::exception& e) {
      start_error_ = new std::string(e.what());
      std::fprintf(stderr,
                   "\n[slurm_tests] *** THE ONE-NODE SLURM DID NOT START: %s ***\n"
                   "[slurm_tests] the suite needs root and Debian's slurm-wlm and munge (make "
                   "setup); every test of it fails.\n",
                   e.what());
      return;
    }
    const auto t1 = std::chrono::steady_clock::now();
    reference_ = new Root{dir_->path() / "reference"};
    fs::create_directories(reference_->dir);
    fs::copy_file(FJ_SMOKE_PARAMS, reference_->params());
    reference_run_ = new Cmd(make(*reference_, "figures", "-j2"));
    const auto t2 = std::chrono::steady_clock::now();
    under_slurm_ = new Root{dir_->path() / "under_slurm"};
    fs::create_directories(under_slurm_->dir);
    fs::copy_file(FJ_SMOKE_PARAMS, under_slurm_->params());
    first_job_ = new BatchJob(submit_figures(*under_slurm_));
    const auto t3 = std::chrono::steady_clock::now();
    auto s = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    std::fprintf(stderr,
                 "[slurm_tests] cluster up in %.1f s; make figures without Slurm %.1f s; "
                 "sbatch figures.sbatch (job %s) %.1f s\n",
                 s(t0, t1), s(t1, t2), first_job_->id.c_str(), s(t2, t3));
  }

  static void TearDownTestSuite() {
    delete slurm_;  // stops every daemon, whatever happened above
    slurm_ = nullptr;
    delete first_job_;
    delete under_slurm_;
    delete reference_run_;
    delete reference_;
    delete start_error_;
    delete dir_;
  }

  void SetUp() override {
    ASSERT_EQ(start_error_, nullptr)
        << "\n*** The one-node Slurm did not start, so nothing of issue 13 can be shown. ***\n"
        << *start_error_ << "\nThe daemons' logs are in the message above, if they got so far.";
    ASSERT_EQ(reference_run_->rc, 0) << reference_run_->out;
    ASSERT_EQ(first_job_->end.state, "COMPLETED")
        << "job " << first_job_->id << " " << first_job_->submit_out << "\n"
        << first_job_->output_text() << "\n"
        << slurm_->logs();
  }

  // `sbatch scripts/slurm/figures.sbatch smoke ...` from the project folder, as in the README,
  // on a root of this suite; waits for the job unless told not to.
  static BatchJob submit_figures(const Root& r, bool wait = true) {
    BatchJob job;
    const std::string output = (r.dir / "slurm-%j.out").string();
    job.id = slurm_->submit(FJ_PROJECT_DIR,
                            "--ntasks=2 --cpus-per-task=1 --output=" + quote(output) +
                                " scripts/slurm/figures.sbatch smoke " + root_variables(r),
                            &job.submit_out);
    job.output = r.dir / ("slurm-" + job.id + ".out");
    if (!job.id.empty() && wait) job.end = slurm_->wait(job.id, 300s);
    return job;
  }

  static std::string audit_all(const Root& r, int* rc) {
    const Cmd c = shell(quote(FJ_AUDIT_EXE) + " --all --root " + quote(r.results().string()));
    *rc = c.rc;
    return c.out;
  }

  static TempDir* dir_;
  static OneNodeSlurm* slurm_;
  static std::string* start_error_;
  static Root* reference_;
  static Cmd* reference_run_;
  static Root* under_slurm_;
  static BatchJob* first_job_;
};
TempDir* SlurmDag::dir_ = nullptr;
OneNodeSlurm* SlurmDag::slurm_ = nullptr;
std::string* SlurmDag::start_error_ = nullptr;
Root* SlurmDag::reference_ = nullptr;
Cmd* SlurmDag::reference_run_ = nullptr;
Root* SlurmDag::under_slurm_ = nullptr;
BatchJob* SlurmDag::first_job_ = nullptr;

// 1. make -j2 figures inside the allocation: every stage (and every figure) ran as a step of the
// batch job, and the artifact, its `started` event and `rendered` events say which.
TEST_F(SlurmDag, EveryStageRanAsAJobStepAndSaysWhich) {
  const Root& r = *under_slurm_;
  const std::string& job = first_job_->id;
  const auto jobs = plan_list(r);
  ASSERT_FALSE(jobs.empty());
  const auto evs = events(r);
  const auto started = started_runs(evs);
  std::set<std::string> steps;
  for (const auto& [key, j] : jobs) {
    SCOPED_TRACE(j.stage + " " + j.label);
    const auto art = fj::store::read_artifact(r.results() / "store" / j.stage / (key + ".h5"));
    const fj::store::Placement& p = art.provenance.placement;
    EXPECT_EQ(p.job_id, job);
    EXPECT_TRUE(std::regex_match(p.step_id, std::regex("[0-9]+"))) << "'" << p.step_id << "'";
    EXPECT_EQ(p.node, OneNodeSlurm::kNode);
    EXPECT_EQ(p.cluster, OneNodeSlurm::kCluster);
    steps.insert(p.step_id);
    // The run's `started` event names the same step.
    ASSERT_TRUE(started.count(art.provenance.run));
    const json& e = started.at(art.provenance.run);
    ASSERT_TRUE(e.contains("slurm")) << e.dump();
    EXPECT_EQ(fj::store::Placement::from_json(e["slurm"]), p) << e.dump();
  }
  EXPECT_EQ(steps.size(), jobs.size()) << "two stages share a job step";

  // render and report go through LAUNCH too: each `rendered` event names a step of the job.
  std::size_t rendered = 0;
  for (const auto& e : evs)
    if (e.value("type", "") == "rendered") {
      ++rendered;
      ASSERT_TRUE(e.contains("slurm")) << e.dump();
      EXPECT_EQ(e["slurm"].value("job_id", ""), job);
      EXPECT_FALSE(e["slurm"].value("step_id", "").empty()) << e.dump();
    }
  EXPECT_EQ(rendered_products(evs).size(), 15u);  // 14 figures and the report
  EXPECT_GE(rendered, 15u);

  // make's log, next to the results: one [dag] line per stage and product.
  const fs::path log = r.results() / "smoke" / ("make-" + job + ".log");
  ASSERT_TRUE(fs::exists(log)) << first_job_->output_text();
  EXPECT_EQ(count(read_text(log), "[dag] "), jobs.size() + 15) << read_text(log);

  // make audit passes on every figure and the report; the lineage says where each stage ran.
  const Cmd a = make(r, "audit");
  EXPECT_EQ(a.rc, 0) << a.out;
  EXPECT_EQ(count(a.out, "audit ok: "), 15u) << a.out;
  int rc = -1;
  const std::string all = audit_all(r, &rc);
  EXPECT_EQ(rc, 0) << all;
  const Cmd fig = shell(quote(FJ_AUDIT_EXE) + " " + quote((r.figures() / "fig1.png").string()) +
                        " --root " + quote(r.results().string()));
  EXPECT_EQ(fig.rc, 0) << fig.out;
  EXPECT_TRUE(std::regex_search(
      fig.out, std::regex("slurm job " + job + " step [0-9]+ on node " + OneNodeSlurm::kNode)))
      << fig.out;
}

// 1. The same question names the same file and the same content with or without Slurm; without
// it nothing about a scheduler is recorded.
TEST_F(SlurmDag, SameKeysAndContentHashesAsWithoutSlurm) {
  const auto jobs = plan_list(*under_slurm_);
  EXPECT_EQ(keys_of(plan_list(*reference_)), keys_of(jobs));
  const auto ours = content_hashes(*under_slurm_), theirs = content_hashes(*reference_);
  EXPECT_EQ(ours.size(), jobs.size());
  EXPECT_EQ(ours, theirs);
  for (const auto& [key, j] : jobs)
    EXPECT_FALSE(placement_of(*reference_, j.stage, key).under_slurm()) << j.label;
  for (const auto& e : events(*reference_)) EXPECT_FALSE(e.contains("slurm")) << e.dump();
  // So are the products, byte for byte: the PNGs, their data tables and the report (a PDF holds
  // the time it was made, and the ledger of written files, .sha256, the PDF's hash).
  std::size_t compared = 0;
  for (const auto& f : files_under(reference_->figures())) {
    if (f.extension() == ".pdf" || f.filename() == ".sha256") continue;
    const fs::path name = fs::relative(f, reference_->figures());
    EXPECT_TRUE(read_text(f) == read_text(under_slurm_->figures() / name)) << name << " differs";
    ++compared;
  }
  EXPECT_GE(compared, 28u);  // 14 PNGs and at least one table each
  EXPECT_EQ(read_text(reference_->report()), read_text(under_slurm_->report()));
}

// 2. A second make figures under Slurm runs nothing; submitted this time by `make submit`.
TEST_F(SlurmDag, SecondRunUnderSlurmRunsNothing) {
  const Root& r = *under_slurm_;
  const std::size_t n = events(r).size();
  const std::string output = (r.dir / "submitted-%j.out").string();
  const Cmd submit =
      slurm_->run(make_command(r, "submit", "CORES=2 SBATCH_ARGS=--output=" + quote(output)));
  std::smatch id;
  ASSERT_TRUE(std::regex_search(submit.out, id, std::regex("Submitted batch job ([0-9]+)")))
      << submit.out;
  const SlurmJobEnd end = slurm_->wait(id[1], 300s);
  const std::string text = read_text(r.dir / ("submitted-" + id[1].str() + ".out"));
  ASSERT_EQ(end.state, "COMPLETED") << submit.out << text;
  EXPECT_EQ(events(r).size(), n) << text;
  EXPECT_EQ(count(text, "[dag] "), 0u) << text;
  EXPECT_NE(text.find("figures of preset smoke"), std::string::npos) << text;
  EXPECT_NE(text.find("make -j2 figures PRESET=smoke"), std::string::npos) << text;
}

// 3. A stage cancelled with scancel mid-run (its step, named by its own `started` event) leaves
// no artifact and no temporary; the next make reruns exactly what did not finish, that stage
// once among them, with the content of the uninterrupted run; the audit tells the story.
TEST_F(SlurmDag, CancelledStepLeavesNothingAndTheNextRunCompletesIt) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  const BatchJob first = submit_figures(r, false);
  ASSERT_FALSE(first.id.empty()) << first.submit_out;

  // The first find_phic (the smoke preset's longest stage) to start: its step is cancelled.
  json victim;
  for (auto until = std::chrono::steady_clock::now() + 120s;
       victim.is_null() && std::chrono::steady_clock::now() < until;) {
    if (fs::exists(r.log()))
      for (const auto& e : events(r))
        if (e.value("type", "") == "started" && e.value("stage", "") == "find_phic") {
          victim = e;
          break;
        }
    if (victim.is_null()) std::this_thread::sleep_for(5ms);
  }
  ASSERT_FALSE(victim.is_null()) << "no find_phic started\n" << first.output_text();
  ASSERT_TRUE(victim.contains("slurm")) << victim.dump();
  const auto placement = fj::store::Placement::from_json(victim["slurm"]);
  ASSERT_EQ(placement.job_id, first.id);
  const Cmd cancel = slurm_->run("scancel " + placement.job_id + "." + placement.step_id);
  ASSERT_EQ(cancel.rc, 0) << cancel.out;
  const SlurmJobEnd end = slurm_->wait(first.id, 300s);
  const std::string output = first.output_text();
  EXPECT_EQ(end.state, "FAILED") << output;  // make failed with the step, so the script did

  // Slurm said why, and make stopped on it. Slurm words it one of two ways, by a race between
  // slurmstepd and srun: "*** STEP <job>.<step> ON <node> CANCELLED AT ..." or srun's own "Job
  // step aborted" with the task "Killed" (seen on a clean-clone CI run, 2026-12-18).
  const bool step_cancelled =
      output.find("STEP " + placement.job_id + "." + placement.step_id) != std::string::npos &&
      output.find("CANCELLED") != std::string::npos;
  const bool step_aborted = output.find("Job step aborted") != std::string::npos &&
                            output.find("Killed") != std::string::npos;
  EXPECT_TRUE(step_cancelled || step_aborted) << output;
  EXPECT_NE(output.find("Error"), std::string::npos) << output;

  const std::string key = victim.value("key", ""), run = victim.value("run", "");
  const auto before = events(r);
  EXPECT_FALSE(ended_runs(before).count(run))
      << "the cancelled step's stage finished before scancel reached it";
  EXPECT_FALSE(fs::exists(r.results() / "store" / "find_phic" / (key + ".h5")));
  EXPECT_FALSE(has_temporary(r));
  std::set<std::string> done;
  for (const auto& k : field_of(before, "finished", "key")) done.insert(k);
  EXPECT_FALSE(done.count(key));

  // The next make runs exactly what did not finish, each once, the cancelled stage among them.
  const BatchJob second = submit_figures(r);
  ASSERT_EQ(second.end.state, "COMPLETED") << second.submit_out << second.output_text();
  const auto after = since(events(r), before.size());
  const auto rerun = field_of(after, "started", "key");
  std::set<std::string> expected;
  for (const auto& k : keys_of(plan_list(r)))
    if (!done.count(k)) expected.insert(k);
  EXPECT_EQ(std::set<std::string>(rerun.begin(), rerun.end()), expected);
  EXPECT_EQ(rerun.size(), expected.size()) << "a stage ran twice";
  EXPECT_EQ(rerun.count(key), 1u);
  EXPECT_EQ(content_hashes(r), content_hashes(*reference_));
  EXPECT_FALSE(has_temporary(r));

  // The audit: interrupted (on that step), then completed; nothing wrong.
  int rc = -1;
  const std::string all = audit_all(r, &rc);
  EXPECT_EQ(rc, 0) << all;
  EXPECT_TRUE(std::regex_search(
      all, std::regex("interrupted_then_completed .*" + key + ".*slurm job " + placement.job_id +
                      " step " + placement.step_id + " on node " + OneNodeSlurm::kNode)))
      << all;
  const Cmd a = make(r, "audit");
  EXPECT_EQ(a.rc, 0) << a.out;
}

// 4. A LAUNCH that cannot run (a partition that does not exist) fails make with Slurm's own
// message; no stage starts, nothing is written, and the log's chain is the one it was.
TEST_F(SlurmDag, LaunchThatCannotRunFailsWithSlurmsMessageAndWritesNothing) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  {  // a log and a store to keep intact: the generate runs, without Slurm
    const Cmd c = make(r, "first-stages", "-j2");
    ASSERT_EQ(c.rc, 0) << c.out;
  }
  const std::string log_before = read_text(r.log());
  const auto store_before = files_under(r.results() / "store");
  ASSERT_FALSE(store_before.empty());

  const Cmd c =
      shell(slurm_->env() +
            make_command(r, "figures", "-j2 LAUNCH='srun --partition=no-such-partition -n1 -c1'"));
  EXPECT_NE(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("srun: error: invalid partition specified: no-such-partition"),
            std::string::npos)
      << c.out;
  EXPECT_NE(c.out.find("Error"), std::string::npos) << c.out;  // make's own line

  EXPECT_EQ(read_text(r.log()), log_before) << "the log changed";
  EXPECT_EQ(files_under(r.results() / "store"), store_before);
  EXPECT_FALSE(has_temporary(r));
  int rc = -1;
  const std::string all = audit_all(r, &rc);
  EXPECT_EQ(rc, 0) << all;
  EXPECT_EQ(all.find("log_chain"), std::string::npos) << all;
}

// The daemons listen on the loopback address alone.
TEST_F(SlurmDag, DaemonsListenOnLoopbackOnly) {
  std::map<int, std::set<std::string>> listening;  // port -> local addresses
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      std::istringstream w(line);
      std::string slot, local, remote, state;
      w >> slot >> local >> remote >> state;
      if (state != "0A") continue;  // LISTEN
      const auto colon = local.rfind(':');
      listening[std::stoi(local.substr(colon + 1), nullptr, 16)].insert(local.substr(0, colon));
    }
  }
  for (const int port : slurm_->ports()) {
    SCOPED_TRACE("port " + std::to_string(port));
    ASSERT_TRUE(listening.count(port)) << "nothing listens on it";
    EXPECT_EQ(listening[port], std::set<std::string>{"0100007F"});  // 127.0.0.1
  }
}

// Every daemon started is stopped by PID, also when a test throws with the cluster up.
TEST(OneNodeSlurmLifetime, EveryDaemonIsStoppedWhenATestThrows) {
  forget_outer_slurm();
  TempDir tmp;
  std::vector<pid_t> pids;
  try {
    OneNodeSlurm cluster(tmp.path());
    pids = cluster.daemon_pids();
    ASSERT_EQ(pids.size(), 3u);
    for (const pid_t p : pids) ASSERT_EQ(kill(p, 0), 0) << p;
    const Cmd c = cluster.run(std::string("srun --nodes=1 --ntasks=1 printenv SLURMD_NODENAME"));
    EXPECT_EQ(c.out, std::string(OneNodeSlurm::kNode) + "\n");
    throw std::runtime_error("a failing test");
  } catch (const SlurmStartError& e) {
    FAIL() << "the one-node Slurm did not start: " << e.what();
  } catch (const std::runtime_error&) {
  }
  for (const pid_t p : pids) EXPECT_NE(kill(p, 0), 0) << "daemon " << p << " still runs";
}

}  // namespace
