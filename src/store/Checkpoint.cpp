#include "store/Checkpoint.h"

#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/BuildInfo.h"

namespace fj::store {

namespace fs = std::filesystem;

namespace {
// The provenance stage of a checkpoint file: never a stage's own name, so that no reader of
// artifacts takes one for an artifact.
std::string checkpoint_stage(const std::string& stage) { return stage + "-checkpoint"; }
}  // namespace

fs::path checkpoint_path(const fs::path& root, const std::string& stage, const std::string& key) {
  return root / "checkpoints" / stage / (key + ".h5");
}

void write_checkpoint(const fs::path& file, const std::string& stage, const std::string& key,
                      const Content& content) {
  const BuildInfo& b = build_info();
  Provenance p;
  p.key = key;
  p.stage = checkpoint_stage(stage);
  p.git_commit = b.git_commit;
  p.git_dirty = b.git_dirty;
  p.compiler = b.compiler;
  p.flags = b.flags;
  p.build_type = b.build_type;
  p.host = host_name();
  p.start_time = p.end_time = utc_now_iso8601();
  p.executable = executable_text();
  write_artifact(file, content, p);
}

std::optional<Checkpoint> read_checkpoint(const fs::path& file, const std::string& stage,
                                          const std::string& key) {
  if (!fs::exists(fs::symlink_status(file))) return std::nullopt;
  Artifact a = load_artifact(file);
  const auto refuse = [&](const std::string& what) {
    throw ArtifactError(file, "refused as a checkpoint: " + what +
                                  " (move it away to start the run from the beginning)");
  };
  if (a.provenance.stage != checkpoint_stage(stage))
    refuse("it is a '" + a.provenance.stage + "' file, not a checkpoint of " + stage);
  if (a.provenance.key != key)
    refuse("it is the checkpoint of key " + a.provenance.key + ", not of " + key);
  if (content_hash(a.content) != a.provenance.content_hash)
    refuse("its data do not hash to its recorded content hash");
  if (a.file_size != a.hdf5_end) refuse("bytes follow its HDF5 end of file");
  Checkpoint c;
  c.content = std::move(a.content);
  c.origin = {a.provenance.git_commit, a.provenance.git_dirty, a.provenance.host,
              a.provenance.end_time};
  return c;
}

void remove_checkpoint(const fs::path& file) {
  std::error_code ec;
  if (!fs::remove(file, ec) && !ec) return;  // there was none
  if (ec) throw std::runtime_error("cannot remove the checkpoint " + file.string() + ": " + ec.message());
  fsync_path(file.parent_path());
}

}  // namespace fj::store
