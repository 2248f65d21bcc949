#pragma once
// Garbage collection of the store (`make gc`, `plan --gc`): artifacts that no preset's current
// plan references are removed, and each removal is a `collected` event in the log, so the log
// keeps their history (the index drops them, the audit knows why they are gone). Checkpoints
// (<root>/checkpoints, store/Checkpoint.h) whose artifact is published or whose key no plan
// references go too (no event: the log never named them); other files there are left alone.

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fj::dag {

struct Garbage {
  struct Item {
    std::filesystem::path file;
    std::string stage, key;
    std::uintmax_t bytes = 0;
  };
  std::vector<Item> items;
  std::vector<Item> checkpoints;
  std::vector<std::filesystem::path> left_alone;  // in checkpoints/, not a checkpoint
  std::uintmax_t bytes = 0;
  std::size_t kept = 0;
};

// The store's artifacts whose key is not in `keep`, and the checkpoints that are garbage.
Garbage find_garbage(const std::filesystem::path& root, const std::set<std::string>& keep);

// Removes them, appending one `collected` event each.
void collect(const std::filesystem::path& root, const Garbage& garbage);

std::string garbage_text(const Garbage& garbage, bool dry_run);

}  // namespace fj::dag
