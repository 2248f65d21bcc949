#include "store/Placement.h"

#include <cstdlib>

namespace fj::store {

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? "" : v;
}

}  // namespace

std::string Placement::text() const {
  if (!under_slurm()) return "";
  std::string s = "slurm job " + job_id;
  s += step_id.empty() ? " (no step)" : " step " + step_id;
  if (!node.empty()) s += " on node " + node;
  if (!cluster.empty()) s += " (cluster " + cluster + ")";
  return s;
}

nlohmann::json Placement::to_json() const {
  return {{"cluster", cluster}, {"job_id", job_id}, {"step_id", step_id}, {"node", node}};
}

Placement Placement::from_json(const nlohmann::json& j) {
  if (!j.is_object()) return {};
  return {j.value("cluster", ""), j.value("job_id", ""), j.value("step_id", ""),
          j.value("node", "")};
}

Placement current_placement() {
  return {env("SLURM_CLUSTER_NAME"), env("SLURM_JOB_ID"), env("SLURM_STEP_ID"),
          env("SLURMD_NODENAME")};
}

}  // namespace fj::store
