#pragma once
// What a long stage has done so far, kept so that a run stopped for any reason (a time limit,
// SIGKILL, a node going away) goes on from there when the same key is run again:
//
//   <root>/checkpoints/<stage>/<key>.h5
//
// An HDF5 file written like an artifact (atomically, with a content hash) but not one: it lives
// outside the store, no event names it, and nothing reads it but the stage that wrote it, which
// removes it once its artifact is published. The stage decides what its content holds; a run
// resumed from it must publish the artifact a run that never stopped would have (its test says
// so bitwise), so the key does not change.

#include <filesystem>
#include <optional>
#include <string>

#include "store/Content.h"

namespace fj::store {

std::filesystem::path checkpoint_path(const std::filesystem::path& root, const std::string& stage,
                                      const std::string& key);

// Who wrote a checkpoint, and when (recorded in the artifact of the run that resumes from it).
struct CheckpointOrigin {
  std::string git_commit;
  bool git_dirty = true;
  std::string host;
  std::string written_at;  // ISO 8601 UTC
};

struct Checkpoint {
  Content content;
  CheckpointOrigin origin;
};

// Writes atomically (a crash leaves the previous checkpoint or this one, never a mix).
void write_checkpoint(const std::filesystem::path& file, const std::string& stage,
                      const std::string& key, const Content& content);

// nullopt when there is no file. A file that is not a checkpoint of this stage and key, or whose
// content does not hash to what it records, is an ArtifactError naming it and what is wrong (it
// is never silently ignored or replaced: it may hold hours of work).
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file,
                                          const std::string& stage, const std::string& key);

void remove_checkpoint(const std::filesystem::path& file);

}  // namespace fj::store
