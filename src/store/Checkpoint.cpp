#include "store/Checkpoint.h"

#include <algorithm>

#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/BuildInfo.h"
#include "store/FileKind.h"
#include "store/Sha256.h"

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

void prepare_checkpoint_folder(const fs::path& file) {
  const fs::path folder = file.parent_path();
  for (fs::path p = folder; !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    const fs::file_type type = fs::status(p, ec).type();
    if (type == fs::file_type::directory) break;
    if (type != fs::file_type::not_found)
      throw ArtifactError(p, "is " + kind_of(type) + ", not a folder: this run's checkpoints go to " +
                                 folder.string() + "; move it away (or give --checkpoint-every 0 "
                                 "and no --time-limit)");
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw ArtifactError(folder, "cannot make the checkpoint folder: " + ec.message());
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
  if (ec == std::errc::not_a_directory) return;  // nor a folder for one (checkpoints/ is a file)
  if (ec) throw std::runtime_error("cannot remove the checkpoint " + file.string() + ": " + ec.message());
  fsync_path(file.parent_path());
}

CheckpointFolder list_checkpoints(const fs::path& root) {
  CheckpointFolder out;
  const fs::path folder = root / "checkpoints";
  std::error_code ec;
  const fs::file_type type = fs::symlink_status(folder, ec).type();
  if (type == fs::file_type::not_found) return out;
  if (type != fs::file_type::directory) {
    out.not_a_folder = kind_of(type);
    return out;
  }
  for (const auto& stage : fs::directory_iterator(folder, ec)) {
    if (!stage.is_directory() || stage.is_symlink()) {
      out.foreign.push_back(stage.path());
      continue;
    }
    for (const auto& entry : fs::directory_iterator(stage.path(), ec)) {
      const fs::path& p = entry.path();
      if (p.filename().string().find(".tmp-") != std::string::npos) continue;
      const std::string key = p.stem().string();
      if (p.extension() == ".h5" && is_sha256_hex(key) && entry.is_regular_file() &&
          !entry.is_symlink())
        out.checkpoints.push_back({p, stage.path().filename().string(), key});
      else
        out.foreign.push_back(p);
    }
  }
  std::sort(out.foreign.begin(), out.foreign.end());
  std::sort(out.checkpoints.begin(), out.checkpoints.end(),
            [](const auto& a, const auto& b) { return a.file < b.file; });
  return out;
}

}  // namespace fj::store
