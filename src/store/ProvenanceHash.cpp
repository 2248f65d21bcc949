#include "store/ProvenanceHash.h"

#include <cstdint>
#include <cstring>

#include "store/Sha256.h"

namespace fj::store {

namespace {

// name, then value, each with its byte count first, so that no two field lists hash alike.
void field(Sha256& h, const std::string& name, const std::string& value) {
  for (const std::string* s : {&name, &value}) {
    const std::uint64_t n = s->size();
    h.update(&n, sizeof n);
    h.update(*s);
  }
}

std::string bits_of(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return std::to_string(u);
}

}  // namespace

std::string provenance_hash(const Provenance& p) {
  Sha256 h;
  h.update("fricjam-provenance-hash 1\n");
  field(h, "key", p.key);
  field(h, "content_hash", p.content_hash);
  field(h, "stage", p.stage);
  field(h, "algorithm_version", std::to_string(p.algorithm_version));
  field(h, "parameters", p.parameters);
  field(h, "key_text", p.key_text);
  field(h, "input_keys", std::to_string(p.input_keys.size()));
  for (const auto& k : p.input_keys) field(h, "input_key", k);
  field(h, "run", p.run);
  field(h, "git_commit", p.git_commit);
  field(h, "git_dirty", p.git_dirty ? "1" : "0");
  field(h, "compiler", p.compiler);
  field(h, "flags", p.flags);
  field(h, "build_type", p.build_type);
  field(h, "threads", std::to_string(p.threads));
  field(h, "execution", p.execution);
  field(h, "host", p.host);
  field(h, "slurm_cluster", p.placement.cluster);
  field(h, "slurm_job_id", p.placement.job_id);
  field(h, "slurm_step_id", p.placement.step_id);
  field(h, "slurm_node", p.placement.node);
  field(h, "start_time", p.start_time);
  field(h, "end_time", p.end_time);
  field(h, "wall_seconds", bits_of(p.wall_seconds));
  field(h, "executable", p.executable);
  field(h, "executable_sha256", p.executable_sha256);
  return h.hex_digest();
}

}  // namespace fj::store
