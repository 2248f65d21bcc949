#pragma once
// The append-only, hash-chained event log results/events.jsonl (docs/store.md, "Event log").
//
// One JSON object per line. Every line carries `seq` (1, 2, ... = its line number) and `prev`,
// the SHA-256 of the previous line's bytes (without the newline); the first line's prev is
// kGenesis. append() holds an exclusive flock on the file while it reads the last line and
// writes the new one with a single write() and an fsync, so concurrent stages (make -j) never
// interleave or fork the chain. An append is all or nothing: a short or failed write (a full disk)
// cuts the file back to its previous length before it throws.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fj::store {

inline const std::string kGenesis(64, '0');

class EventLog {
 public:
  explicit EventLog(std::filesystem::path file) : file_(std::move(file)) {}

  const std::filesystem::path& file() const { return file_; }

  // Appends `event` (an object with a "type") after adding seq, prev and time; returns the
  // line as written. Throws if the log's last line is torn or not a chained event, or if the
  // line cannot be written whole (the log is then as it was).
  nlohmann::json append(nlohmann::json event) const;

  // The recovery of audit --repair: when the file does not end with a newline, cuts the torn
  // last line and appends a `repaired` event that holds the removed bytes (as text), their
  // count and SHA-256. Returns that event; nullopt when there was nothing to repair.
  std::optional<nlohmann::json> repair_torn_tail() const;

  struct Line {
    std::size_t number;                   // 1-based
    std::string text;                     // without the newline
    std::optional<nlohmann::json> event;  // nullopt when the line is not a JSON object
  };
  // Every line; `torn_tail` is set when the file does not end with a newline. Holds a shared
  // flock while reading, so an append in progress is never seen half written.
  std::vector<Line> read(bool* torn_tail = nullptr) const;

 private:
  std::filesystem::path file_;
};

// The first broken link of the chain, if any.
struct ChainBreak {
  std::size_t line;     // the line whose link fails
  std::string problem;  // why, in one sentence
};
std::optional<ChainBreak> check_chain(const std::vector<EventLog::Line>& lines, bool torn_tail);

// Event constructors, so every writer spells the types and fields the same way.
namespace events {
nlohmann::json started(const std::string& run, const std::string& stage, const std::string& key,
                       std::int64_t algorithm_version, const std::vector<std::string>& input_keys,
                       const std::string& parameters_yaml, const std::string& execution_yaml);
// provenance_sha256: store::provenance_hash of the artifact written (omitted when empty).
nlohmann::json finished(const std::string& run, const std::string& stage, const std::string& key,
                        const std::string& path, const std::string& content_hash,
                        double wall_seconds, const std::string& provenance_sha256 = "");
nlohmann::json failed(const std::string& run, const std::string& stage, const std::string& key,
                      const std::string& error);
nlohmann::json rendered(const std::string& figure, const std::string& figure_sha256,
                        const std::vector<std::string>& input_keys);
}  // namespace events

}  // namespace fj::store
