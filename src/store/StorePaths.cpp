#include "store/StorePaths.h"

namespace fj::store {
namespace fs = std::filesystem;

fs::path store_dir(const fs::path& root) {
  return root / "store";
}

fs::path artifact_path(const fs::path& root, const std::string& stage, const std::string& key) {
  return store_dir(root) / stage / (key + ".h5");
}

fs::path log_path(const fs::path& root) {
  return root / "events.jsonl";
}

fs::path index_path(const fs::path& root) {
  return root / "index.json";
}

std::optional<fs::path> find_artifact(const fs::path& root, const std::string& key) {
  std::error_code ec;
  for (const auto& stage : fs::directory_iterator(store_dir(root), ec)) {
    if (!stage.is_directory()) continue;
    const fs::path p = stage.path() / (key + ".h5");
    if (fs::is_regular_file(p)) return p;
  }
  return std::nullopt;
}

bool is_in_store(const fs::path& root, const fs::path& file) {
  std::error_code ec;
  const fs::path store = fs::weakly_canonical(fs::absolute(store_dir(root)), ec);
  const fs::path abs = fs::weakly_canonical(fs::absolute(file), ec);
  const fs::path rel = abs.lexically_relative(store);
  return !rel.empty() && *rel.begin() != ".." && rel != ".";
}

namespace {
fs::path project_dir(const fs::path& root) {
  return fs::weakly_canonical(fs::absolute(root)).parent_path();
}
}  // namespace

std::string figure_record_path(const fs::path& root, const fs::path& figure) {
  const fs::path abs = fs::weakly_canonical(fs::absolute(figure));
  const fs::path rel = abs.lexically_relative(project_dir(root));
  if (rel.empty() || *rel.begin() == "..") return abs.string();
  return rel.string();
}

fs::path resolve_figure(const fs::path& root, const std::string& recorded) {
  const fs::path p(recorded);
  return p.is_absolute() ? p : project_dir(root) / p;
}

}  // namespace fj::store
