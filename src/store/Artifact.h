#pragma once
// One artifact = one HDF5 file: the Content (datasets and descriptive attributes) plus the
// provenance, stored as attributes of the root group. Writes are atomic (temporary name in the
// same folder, fsync of file and folder, rename); reads verify the content hash and the key and
// refuse a file that does not match, naming it.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "store/Content.h"
#include "store/Placement.h"

namespace fj::store {

inline constexpr const char* kArtifactSchema = "fricjam-artifact 1";

struct Provenance {
  std::string key;
  std::string content_hash;  // filled by write_artifact
  std::string stage;
  std::int64_t algorithm_version = 0;
  std::string parameters;  // YAML text (params_yaml)
  std::string key_text;    // the exact text whose SHA-256 is the key
  std::vector<std::string> input_keys;
  std::string run;  // id shared with the run's log events
  std::string git_commit;
  bool git_dirty = true;
  std::string compiler;
  std::string flags;
  std::string build_type;
  std::int64_t threads = 1;
  std::string execution;  // execution settings as YAML text (never in the key)
  std::string host;
  Placement placement;     // Slurm's job, step and node; attributes slurm_* only under Slurm
  std::string start_time;  // ISO 8601 UTC
  std::string end_time;
  double wall_seconds = 0.0;
  std::string executable;  // path of the program that wrote it
  std::string executable_sha256;
};

// Every field of a provenance as visit(name, field), in the one order in which the artifact stores
// them and the provenance hash reads them (store/ProvenanceHash.h), so that no field is written
// and not hashed. `P` is Provenance or const Provenance; fields are std::string, std::int64_t,
// bool, double or std::vector<std::string>.
template <class P, class Visit>
void for_each_field(P& p, Visit&& visit) {
  visit("key", p.key);
  visit("content_hash", p.content_hash);
  visit("stage", p.stage);
  visit("algorithm_version", p.algorithm_version);
  visit("parameters", p.parameters);
  visit("key_text", p.key_text);
  visit("input_keys", p.input_keys);
  visit("run", p.run);
  visit("git_commit", p.git_commit);
  visit("git_dirty", p.git_dirty);
  visit("compiler", p.compiler);
  visit("flags", p.flags);
  visit("build_type", p.build_type);
  visit("threads", p.threads);
  visit("execution", p.execution);
  visit("host", p.host);
  visit("slurm_cluster", p.placement.cluster);
  visit("slurm_job_id", p.placement.job_id);
  visit("slurm_step_id", p.placement.step_id);
  visit("slurm_node", p.placement.node);
  visit("start_time", p.start_time);
  visit("end_time", p.end_time);
  visit("wall_seconds", p.wall_seconds);
  visit("executable", p.executable);
  visit("executable_sha256", p.executable_sha256);
}

class ArtifactError : public std::runtime_error {
 public:
  ArtifactError(const std::filesystem::path& file, const std::string& what)
      : std::runtime_error(file.string() + ": " + what), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

struct WriteOptions {
  // Called after each dataset is written (progress; the crash test stops a writer here).
  std::function<void(const std::string& dataset)> on_dataset;
};

// Writes `content` with `provenance` to `file` atomically and returns the content hash (also
// stored into provenance.content_hash). Creates the folder. Replaces an existing file.
std::string write_artifact(const std::filesystem::path& file, const Content& content,
                           Provenance& provenance, const WriteOptions& options = {});

struct Artifact {
  std::filesystem::path file;
  Provenance provenance;
  Content content;
  // The file's size and HDF5's end of file (the superblock's end-of-file address): equal for a
  // file write_artifact wrote; more bytes than that were appended to it.
  std::uint64_t file_size = 0;
  std::uint64_t hdf5_end = 0;
};

// Reads without verifying anything (for the audit, which reports rather than refuses).
// Throws ArtifactError if the file is not a readable artifact at all.
Artifact load_artifact(const std::filesystem::path& file);

// What is wrong with an artifact, one sentence each; empty when it verifies: the recorded
// content hash equals the hash of the data, nothing follows the HDF5 end of file, the key is the
// SHA-256 of the key text, the key text follows from the recorded stage, version, parameters and
// inputs, and (when check_file_name) the file is named <key>.h5.
std::vector<std::string> verify_artifact(const Artifact& artifact, bool check_file_name = true);

// The key recorded in an HDF5 artifact (its root attribute `key`), without reading its data;
// nullopt when the file is not an artifact.
std::optional<std::string> stored_key(const std::filesystem::path& file);

// load + verify; throws ArtifactError naming the file and every problem.
Artifact read_artifact(const std::filesystem::path& file, bool check_file_name = true);

// The temporary names write_artifact uses for `file`, and removal of those left by writers that
// no longer run (a SIGKILLed stage). Returns the removed paths.
bool is_temporary_name(const std::filesystem::path& file);
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& file);


}  // namespace fj::store
