#include "store/ProvenanceCheck.h"

#include "store/BuildInfo.h"
#include "store/Placement.h"
#include "store/ProvenanceHash.h"
#include "store/Sha256.h"

namespace fj::store {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<Finding> provenance_against_run(const Provenance& p, const std::string& s,
                                            const std::optional<LoggedEvent>& started,
                                            const std::optional<LoggedEvent>& finished) {
  if (!started)
    return {Finding::error("provenance_differs_from_log", s,
                           "its run id " + p.run + " is in no `started` event of the log (the " +
                               "artifact's provenance was edited)")};
  const json& e = *started->event;
  std::vector<std::string> differ;
  auto same = [&](const char* field, bool equal) {
    if (!equal) differ.push_back(field);
  };
  same("key", e.value("key", "") == p.key);
  same("stage", e.value("stage", "") == p.stage);
  same("algorithm_version", e.value("algorithm_version", std::int64_t{-1}) == p.algorithm_version);
  same("parameters", e.value("parameters", "") == p.parameters);
  same("input_keys", e.value("input_keys", std::vector<std::string>{}) == p.input_keys);
  same("execution", e.value("execution", "") == p.execution);
  same("git_commit", e.value("git_commit", "") == p.git_commit);
  same("git_dirty", e.contains("git_dirty") && e["git_dirty"].is_boolean() &&
                        e["git_dirty"].get<bool>() == p.git_dirty);
  same("executable", same_executable(e.value("executable", ""), p.executable));
  same("executable_sha256", e.value("executable_sha256", "") == p.executable_sha256);
  same("host", e.value("host", "") == p.host);
  same("slurm", Placement::from_json(e.value("slurm", json::object())) == p.placement);
  std::string where = "the `started` event at line " + std::to_string(started->line);
  if (finished) {
    const json& f = *finished->event;
    if (f.contains("provenance_sha256") && f["provenance_sha256"] != provenance_hash(p)) {
      if (differ.empty()) differ.push_back("compiler, flags, build type, threads or times");
      where += " and the provenance hash of the `finished` event at line " + std::to_string(finished->line);
    }
  }
  if (differ.empty()) return {};
  std::string fields;
  for (const auto& d : differ) fields += (fields.empty() ? "" : ", ") + d;
  return {Finding::error("provenance_differs_from_log", s,
                         "its provenance (" + fields + ") disagrees with " + where + " of its run " +
                             p.run + " (edited after it was written)")};
}

std::optional<Finding> ExecutableCheck::check(const Provenance& p, const std::string& s) {
  const std::string name = fs::path(p.executable).filename().string();
  if (bin_dir_.empty())
    return Finding::warning("executable_unknown", s, "no build folder given to compare " + name);
  const fs::path current = bin_dir_ / name;
  auto it = hashes_.find(current.string());
  if (it == hashes_.end()) {
    std::string h;
    try {
      h = Sha256::of_file(current);
    } catch (const std::exception&) {
    }
    it = hashes_.emplace(current.string(), h).first;
  }
  if (it->second.empty())
    return Finding::warning("executable_unknown", s,
                            "made by " + name + ", which is not in the current build (" +
                                bin_dir_.string() + ")");
  if (it->second != p.executable_sha256)
    return Finding::warning("executable_changed", s,
                            "made by an executable " + name + " whose SHA-256 (" +
                                short_hash(p.executable_sha256) + ") differs from the current " +
                                "build's (" + short_hash(it->second) + ")");
  return std::nullopt;
}

}  // namespace fj::store
