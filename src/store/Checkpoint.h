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
#include <vector>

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

// Makes the folder `file` goes in, before the run that will write it: a path on the way that is
// not a folder (`echo x > <root>/checkpoints`) is an ArtifactError naming it, so that the run is
// refused at its start and not at its first checkpoint, minutes or hours in.
void prepare_checkpoint_folder(const std::filesystem::path& file);

// Writes atomically (a crash leaves the previous checkpoint or this one, never a mix).
void write_checkpoint(const std::filesystem::path& file, const std::string& stage,
                      const std::string& key, const Content& content);

// nullopt when there is no file. A file that is not a checkpoint of this stage and key, or whose
// content does not hash to what it records, is an ArtifactError naming it and what is wrong (it
// is never silently ignored or replaced: it may hold hours of work).
std::optional<Checkpoint> read_checkpoint(const std::filesystem::path& file,
                                          const std::string& stage, const std::string& key);

void remove_checkpoint(const std::filesystem::path& file);

// What <root>/checkpoints holds, read alike by the audit (a checkpoint whose artifact is
// published is stale; anything else there is not the pipeline's) and by gc (which removes the
// stale and the unreferenced, and leaves the rest alone). Temporaries (.tmp-) are left out: the
// audit reports them as it reports every temporary.
struct CheckpointFolder {
  struct Entry {
    std::filesystem::path file;
    std::string stage, key;
  };
  std::vector<Entry> checkpoints;            // <stage>/<key>.h5, regular files
  std::vector<std::filesystem::path> foreign;  // any other entry
  // When <root>/checkpoints exists and is not a folder: what it is ("a regular file", ...).
  std::optional<std::string> not_a_folder;
};
CheckpointFolder list_checkpoints(const std::filesystem::path& root);

}  // namespace fj::store
