#pragma once
// Where things live under a results root (default "results/"; tests use a temporary folder):
//   <root>/store/<stage>/<key>.h5   artifacts
//   <root>/events.jsonl             the event log
//   <root>/index.json               the store index, a projection of the log

#include <filesystem>
#include <optional>
#include <string>

namespace fj::store {

std::filesystem::path store_dir(const std::filesystem::path& root);
std::filesystem::path artifact_path(const std::filesystem::path& root, const std::string& stage,
                                    const std::string& key);
std::filesystem::path log_path(const std::filesystem::path& root);
std::filesystem::path index_path(const std::filesystem::path& root);

// The artifact file of `key` in any stage folder, if there is one.
std::optional<std::filesystem::path> find_artifact(const std::filesystem::path& root,
                                                   const std::string& key);

// True when `file` (symbolic links resolved) lies under <root>/store.
bool is_in_store(const std::filesystem::path& root, const std::filesystem::path& file);

// Figures are recorded relative to the folder that holds the root (the project folder), so that
// the log does not depend on where the project is checked out. Absolute when outside it.
std::string figure_record_path(const std::filesystem::path& root,
                               const std::filesystem::path& figure);
std::filesystem::path resolve_figure(const std::filesystem::path& root,
                                     const std::string& recorded);

}  // namespace fj::store
