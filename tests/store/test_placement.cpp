// Where Slurm placed a run (store/Placement.h): recorded in the artifact and in the `started` and
// `rendered` events when the process runs in a Slurm job, absent otherwise, and never in the key
// or the content hash. Slurm's variables are set by hand here; tests/slurm shows the same under a
// real Slurm.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <map>
#include <optional>

#include "TestUtil.h"
#include "store/Artifact.h"
#include "store/EventLog.h"
#include "store/Placement.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const char* const kVariables[] = {"SLURM_CLUSTER_NAME", "SLURM_JOB_ID", "SLURM_STEP_ID",
                                  "SLURMD_NODENAME"};

// Sets Slurm's variables of a job step for its lifetime (unset: not in a job), then puts back
// whatever the process had.
class SlurmVariables {
 public:
  explicit SlurmVariables(const std::map<std::string, std::string>& values) {
    for (const char* name : kVariables) {
      const char* old = getenv(name);
      saved_[name] = old ? std::optional<std::string>(old) : std::nullopt;
      unsetenv(name);
    }
    for (const auto& [name, value] : values) setenv(name.c_str(), value.c_str(), 1);
  }
  ~SlurmVariables() {
    for (const auto& [name, value] : saved_)
      if (value)
        setenv(name.c_str(), value->c_str(), 1);
      else
        unsetenv(name.c_str());
  }

 private:
  std::map<std::string, std::optional<std::string>> saved_;
};

const std::map<std::string, std::string> kNotInAJob;
const std::map<std::string, std::string> kStep = {{"SLURM_CLUSTER_NAME", "c1"},
                                                  {"SLURM_JOB_ID", "77"},
                                                  {"SLURM_STEP_ID", "3"},
                                                  {"SLURMD_NODENAME", "n017"}};

TEST(SlurmPlacement, IsReadFromTheEnvironmentOfAJobStep) {
  {
    SlurmVariables step(kStep);
    const Placement p = current_placement();
    EXPECT_EQ(p, (Placement{"c1", "77", "3", "n017"}));
    EXPECT_EQ(p.text(), "slurm job 77 step 3 on node n017 (cluster c1)");
    EXPECT_EQ(Placement::from_json(p.to_json()), p);
  }
  {  // the batch script itself: a job, no step
    SlurmVariables batch(std::map<std::string, std::string>{{"SLURM_JOB_ID", "9"}});
    EXPECT_EQ(current_placement().text(), "slurm job 9 (no step)");
  }
  SlurmVariables none(kNotInAJob);
  EXPECT_FALSE(current_placement().under_slurm());
  EXPECT_EQ(current_placement().text(), "");
}

// One stage run in a job step and the same run outside Slurm: the same key and content hash;
// the placement in the first artifact, its `started` event and its audit lineage only.
TEST(SlurmPlacement, IsRecordedInTheArtifactAndItsEventButNotInTheKey) {
  TempDir slurm_root, plain_root;
  auto run_in = [](const fs::path& root) {
    StageRun run(root, "compress", 1, YAML::Load("{mu: 0.01, phi: 0.84}"), {});
    const std::string hash = run.finish(test::state_content(64, 40, 9));
    return std::make_pair(run.output_path(), hash);
  };
  std::pair<fs::path, std::string> in_slurm, plain;
  {
    SlurmVariables step(kStep);
    in_slurm = run_in(slurm_root.path());
  }
  {
    SlurmVariables none(kNotInAJob);
    plain = run_in(plain_root.path());
  }
  EXPECT_EQ(in_slurm.first.filename(), plain.first.filename());  // the key
  EXPECT_EQ(in_slurm.second, plain.second);                      // the content hash

  const Artifact a = read_artifact(in_slurm.first), b = read_artifact(plain.first);
  EXPECT_EQ(a.provenance.placement, (Placement{"c1", "77", "3", "n017"}));
  EXPECT_FALSE(b.provenance.placement.under_slurm());
  EXPECT_EQ(a.provenance.key_text, b.provenance.key_text);

  const auto started = [](const fs::path& root) {
    for (const auto& line : EventLog(log_path(root)).read())
      if (line.event && line.event->value("type", "") == "started") return *line.event;
    return nlohmann::json();
  };
  const auto e = started(slurm_root.path());
  ASSERT_TRUE(e.contains("slurm")) << e.dump();
  EXPECT_EQ(Placement::from_json(e["slurm"]), a.provenance.placement);
  EXPECT_FALSE(started(plain_root.path()).contains("slurm"));

  const auto lineage = test::audit(slurm_root.path(), test::quote(in_slurm.first.string()));
  EXPECT_EQ(lineage.rc, 0) << lineage.out;
  EXPECT_NE(lineage.out.find("slurm job 77 step 3 on node n017 (cluster c1)"), std::string::npos)
      << lineage.out;
  const auto plain_lineage = test::audit(plain_root.path(), test::quote(plain.first.string()));
  EXPECT_EQ(plain_lineage.out.find("slurm"), std::string::npos) << plain_lineage.out;
}

// A run killed in a job step is reported with the step it ran in, so that the audit of a
// cancelled job says which step it was.
TEST(SlurmPlacement, AnInterruptedRunIsReportedWithItsStep) {
  TempDir root;
  {
    SlurmVariables step(kStep);
    auto e = events::started("deadbeef", "shear", std::string(64, 'a'), 1, {}, "{}\n", "{}\n");
    e["pid"] = 0;  // no process: not running, so interrupted
    EventLog(log_path(root.path())).append(e);
  }
  const auto r = test::audit(root.path(), "--all");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("interrupted_run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("slurm job 77 step 3 on node n017"), std::string::npos) << r.out;
}

TEST(SlurmPlacement, IsRecordedInRenderedEvents) {
  TempDir root;
  const fs::path figure = root / "fig.png";
  std::ofstream(figure) << "png";
  SlurmVariables step(kStep);
  const auto e = record_rendered(root.path(), figure, {});
  ASSERT_TRUE(e.contains("slurm")) << e.dump();
  EXPECT_EQ(Placement::from_json(e["slurm"]).step_id, "3");
}

}  // namespace
}  // namespace fj::store
