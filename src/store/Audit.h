#pragma once
// The provenance audit (docs/store.md, "Audit"): re-hashes artifacts and figures, checks the
// log's chain and that log and store agree, and walks a figure or artifact back to the params
// and code that made it. A library so that tests and the `audit` executable share it.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "store/AuditReport.h"

namespace fj::store {

struct AuditOptions {
  std::filesystem::path root = "results";
  // Folder with the current build's executables, to compare the recorded executable hashes;
  // empty: not compared (a warning says so).
  std::filesystem::path bin_dir;
  // HEAD of the source tree, to compare the recorded commits; nullopt: not compared.
  std::optional<std::string> head_commit;
};

// Bad input (a target that is neither a file nor a key): the executable exits 2 on it.
struct AuditInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole store and the whole log.
AuditReport audit_all(const AuditOptions& options);

// The lineage of one figure file, artifact file or key, plus the log's chain.
AuditReport audit_target(const AuditOptions& options, const std::string& target);

}  // namespace fj::store
