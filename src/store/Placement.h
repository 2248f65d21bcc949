#pragma once
// Where a batch scheduler placed a run: the Slurm cluster, job, step and node, as Slurm tells a
// job step through its environment. Recorded in the artifact (attributes slurm_*) and in the
// `started` and `rendered` events (field "slurm"), and never in a key: the same question names
// the same file wherever it ran. Outside Slurm every field is empty and nothing is recorded.

#include <nlohmann/json.hpp>
#include <string>

namespace fj::store {

struct Placement {
  std::string cluster;  // SLURM_CLUSTER_NAME
  std::string job_id;   // SLURM_JOB_ID: set in every process of a job, batch script included
  std::string step_id;  // SLURM_STEP_ID: set in a job step (srun), not in the batch script
  std::string node;     // SLURMD_NODENAME: the node's name in slurm.conf (not always the host)

  bool under_slurm() const { return !job_id.empty(); }
  // "job 12 step 3 on node n017 (cluster c)"; "" outside Slurm.
  std::string text() const;
  nlohmann::json to_json() const;                       // {cluster, job_id, step_id, node}
  static Placement from_json(const nlohmann::json& j);  // a missing field is empty
  bool operator==(const Placement&) const = default;
};

// The placement of this process, read from its environment now.
Placement current_placement();

}  // namespace fj::store
