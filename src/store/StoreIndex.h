#pragma once
// The store index: which keys exist and which event made each. It is a projection of the event
// log and nothing else, so it can always be rebuilt from the log (audit --rebuild-index); the
// file <root>/index.json is a convenience for readers, never a source of truth.

#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "store/EventLog.h"

namespace fj::store {

struct IndexEntry {
  std::string key;
  std::string stage;
  std::string path;          // relative to the root, e.g. store/shear/<key>.h5
  std::string content_hash;  // of the latest finished event for the key
  std::string run;
  std::size_t line = 0;                  // the line of that event in events.jsonl
  std::set<std::string> content_hashes;  // of every finished event for the key
};

class StoreIndex {
 public:
  // The latest `finished` event per key wins (a key is remade after its file was removed).
  static StoreIndex project(const std::vector<EventLog::Line>& lines);

  const std::map<std::string, IndexEntry>& entries() const { return entries_; }
  const IndexEntry* find(const std::string& key) const;

  nlohmann::json to_json() const;
  // Writes atomically (temporary name, fsync, rename).
  void save(const std::filesystem::path& file) const;
  static nlohmann::json load_json(const std::filesystem::path& file);

  std::size_t log_lines() const { return log_lines_; }
  const std::string& log_head() const { return log_head_; }  // SHA-256 of the last line

 private:
  std::map<std::string, IndexEntry> entries_;
  std::size_t log_lines_ = 0;
  std::string log_head_;
};

// Reads <root>/events.jsonl, refuses a broken chain (throws naming the first broken link),
// writes <root>/index.json and returns the index.
StoreIndex rebuild_index(const std::filesystem::path& root);

}  // namespace fj::store
