#pragma once
// What the audit found (store/Audit.h): findings, the lineage tree of a figure or artifact, and
// the report as text for people and as JSON for tools (docs/store.md, "Audit").

#include <cstddef>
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

  static Finding error(std::string check, std::string subject, std::string message) {
    return {Severity::kError, std::move(check), std::move(subject), std::move(message)};
  }
  static Finding warning(std::string check, std::string subject, std::string message) {
    return {Severity::kWarning, std::move(check), std::move(subject), std::move(message)};
  }
};

// The first 12 hex digits of a hash, for messages.
inline std::string short_hash(const std::string& h) { return h.size() > 12 ? h.substr(0, 12) : h; }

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

std::string to_string(Severity s);

}  // namespace fj::store
