#pragma once
// The provenance audit (docs/store.md, "Audit"): re-hashes artifacts and figures, checks the
// log's chain and that log and store agree, and walks a figure or artifact back to the params
// and code that made it. A library so that tests and the `audit` executable share it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fj::store {

enum class Severity { kError, kWarning };

struct Finding {
  Severity severity;
  std::string check;    // stable name, e.g. "artifact_modified" (see docs/store.md)
  std::string subject;  // the file, key or log line concerned
  std::string message;  // one sentence for people
};

struct LineageNode {
  std::string kind;  // "figure" or "artifact"
  std::string file;  // as found on disk ("" when missing)
  std::string stage, key;
  std::string parameters;         // canonical one-line params
  std::string code;               // algorithm version, commit, dirty flag, executable hash
  std::string made;               // when, where, by which event
  std::vector<Finding> findings;  // about this node only
  std::vector<LineageNode> inputs;
  bool repeated = false;  // already shown higher up in the tree
};

struct AuditOptions {
  std::filesystem::path root = "results";
  // Folder with the current build's executables, to compare the recorded executable hashes;
  // empty: not compared (a warning says so).
  std::filesystem::path bin_dir;
  // HEAD of the source tree, to compare the recorded commits; nullopt: not compared.
  std::optional<std::string> head_commit;
};

struct AuditReport {
  std::vector<Finding> findings;  // everything, including the lineage's
  std::optional<LineageNode> lineage;
  std::size_t log_lines = 0;
  std::string log_head;  // SHA-256 of the last log line: note it to detect later truncation
  std::size_t artifacts_checked = 0;
  std::size_t lineage_findings = 0;  // the last ones of `findings`, already shown in the tree

  std::size_t errors() const;
  std::size_t warnings() const;
  bool ok() const { return errors() == 0; }
  nlohmann::json to_json() const;
  std::string to_text() const;
};

// Bad input (a target that is neither a file nor a key): the executable exits 2 on it.
struct AuditInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole store and the whole log.
AuditReport audit_all(const AuditOptions& options);

// The lineage of one figure file, artifact file or key, plus the log's chain.
AuditReport audit_target(const AuditOptions& options, const std::string& target);

std::string to_string(Severity s);

}  // namespace fj::store
