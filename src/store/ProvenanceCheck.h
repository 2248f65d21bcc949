#pragma once
// How the audit (store/Audit.h) checks what made one artifact: its provenance against the events
// of the run that made it, and its executable against the current build.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "store/Artifact.h"
#include "store/AuditReport.h"

namespace fj::store {

// An event of the log and its line number.
struct LoggedEvent {
  const nlohmann::json* event;
  std::size_t line;
};

// A logged artifact's provenance against its run: the facts its `started` event holds, and the
// provenance hash its `finished` event recorded (which covers what the log does not repeat:
// compiler, flags, build type, threads, times). No `started` event: the run id was edited.
// `subject` names the artifact in the findings.
std::vector<Finding> provenance_against_run(const Provenance& p, const std::string& subject,
                                            const std::optional<LoggedEvent>& started,
                                            const std::optional<LoggedEvent>& finished);

// The executable an artifact records against the one of that name in the current build (each
// hashed once). An empty build folder: not compared, and a warning says so.
class ExecutableCheck {
 public:
  explicit ExecutableCheck(std::filesystem::path bin_dir) : bin_dir_(std::move(bin_dir)) {}
  std::optional<Finding> check(const Provenance& p, const std::string& subject);

 private:
  std::filesystem::path bin_dir_;
  std::map<std::string, std::string> hashes_;  // file -> SHA-256, "" when unreadable
};

}  // namespace fj::store
