#include "store/StoreIndex.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace fs = std::filesystem;

StoreIndex StoreIndex::project(const std::vector<EventLog::Line>& lines) {
  StoreIndex index;
  for (const auto& line : lines) {
    if (!line.event) continue;
    const auto& e = *line.event;
    // gc removed the artifact (dag/Collect.h): the log keeps its history, the index forgets it.
    if (e.value("type", "") == "collected") {
      index.entries_.erase(e.value("key", ""));
      continue;
    }
    if (e.value("type", "") != "finished") continue;
    IndexEntry& entry = index.entries_[e.value("key", "")];
    entry.key = e.value("key", "");
    entry.stage = e.value("stage", "");
    entry.path = e.value("path", "");
    entry.content_hash = e.value("content_hash", "");
    entry.run = e.value("run", "");
    entry.line = line.number;
    entry.content_hashes.insert(entry.content_hash);
  }
  index.log_lines_ = lines.size();
  index.log_head_ = lines.empty() ? kGenesis : Sha256::of(lines.back().text);
  return index;
}

const IndexEntry* StoreIndex::find(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

nlohmann::json StoreIndex::to_json() const {
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& [key, e] : entries_)
    keys[key] = {{"stage", e.stage}, {"path", e.path}, {"content_hash", e.content_hash},
                 {"run", e.run},     {"line", e.line}, {"content_hashes", e.content_hashes}};
  return {{"scheme", "fricjam-index 1"},
          {"log_lines", log_lines_},
          {"log_head", log_head_},
          {"keys", keys}};
}

void StoreIndex::save(const fs::path& file) const {
  write_file_atomically(file, to_json().dump(2) + "\n");
}

nlohmann::json StoreIndex::load_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return nlohmann::json::parse(in);
}

StoreIndex rebuild_index(const fs::path& root) {
  bool torn = false;
  const auto lines = EventLog(log_path(root)).read(&torn);
  if (auto brk = check_chain(lines, torn))
    throw std::runtime_error(log_path(root).string() + ": chain broken at " + brk->problem +
                             "; not rebuilding the index from a log that does not verify");
  StoreIndex index = StoreIndex::project(lines);
  index.save(index_path(root));
  return index;
}

}  // namespace fj::store
