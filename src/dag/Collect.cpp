#include "dag/Collect.h"

#include <cstdio>
#include <sstream>

#include "store/Artifact.h"
#include "store/Checkpoint.h"
#include "store/EventLog.h"
#include "store/StorePaths.h"

namespace fj::dag {

namespace fs = std::filesystem;

Garbage find_garbage(const fs::path& root, const std::set<std::string>& keep) {
  Garbage g;
  std::error_code ec;
  for (const auto& stage : fs::directory_iterator(store::store_dir(root), ec)) {
    if (!stage.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(stage.path())) {
      const fs::path& p = entry.path();
      if (p.extension() != ".h5" || !entry.is_regular_file() || store::is_temporary_name(p)) continue;
      const std::string key = p.stem().string();
      if (keep.count(key)) {
        ++g.kept;
        continue;
      }
      const std::uintmax_t bytes = entry.file_size();
      g.items.push_back({p, stage.path().filename().string(), key, bytes});
      g.bytes += bytes;
    }
  }
  const store::CheckpointFolder folder = store::list_checkpoints(root);
  for (const auto& c : folder.checkpoints) {
    // A checkpoint a plan still needs (a paused run of a key not yet published) stays.
    if (keep.count(c.key) && !store::find_artifact(root, c.key)) continue;
    const std::uintmax_t bytes = fs::file_size(c.file, ec);
    g.checkpoints.push_back({c.file, c.stage, c.key, ec ? 0 : bytes});
    g.bytes += ec ? 0 : bytes;
  }
  g.left_alone = folder.foreign;
  return g;
}

void collect(const fs::path& root, const Garbage& garbage) {
  const store::EventLog log(store::log_path(root));
  for (const auto& item : garbage.items) {
    fs::remove(item.file);
    log.append({{"type", "collected"},
                {"stage", item.stage},
                {"key", item.key},
                {"path", fs::relative(item.file, root).string()},
                {"bytes", item.bytes}});
  }
  for (const auto& c : garbage.checkpoints) store::remove_checkpoint(c.file);
}

std::string garbage_text(const Garbage& g, bool dry_run) {
  std::ostringstream o;
  char line[160];
  for (const auto& item : g.items) {
    std::snprintf(line, sizeof line, "  %s %-12s %s  %.1f kB\n", dry_run ? "would remove" : "removed",
                  item.stage.c_str(), item.key.substr(0, 16).c_str(),
                  static_cast<double>(item.bytes) / 1e3);
    o << line;
  }
  for (const auto& c : g.checkpoints) {
    std::snprintf(line, sizeof line, "  %s checkpoint %-12s %s  %.1f kB\n",
                  dry_run ? "would remove" : "removed", c.stage.c_str(), c.key.substr(0, 16).c_str(),
                  static_cast<double>(c.bytes) / 1e3);
    o << line;
  }
  for (const auto& f : g.left_alone) o << "  left alone: " << f.string() << " (not a checkpoint)\n";
  std::snprintf(line, sizeof line,
                "gc: %s %zu artifact(s) and %zu checkpoint(s), %.2f MB; %zu referenced by a "
                "preset's plan kept\n",
                dry_run ? "would remove" : "removed", g.items.size(), g.checkpoints.size(),
                static_cast<double>(g.bytes) / 1e6, g.kept);
  o << line;
  return o.str();
}

}  // namespace fj::dag
