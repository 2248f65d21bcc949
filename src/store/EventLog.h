#pragma once
// The append-only, hash-chained event log results/events.jsonl (docs/store.md, "Event log").
//
// One JSON object per line. Every line carries `seq` (1, 2, ... = its line number) and `prev`,
// the SHA-256 of the previous line's bytes (without the newline); the first line's prev is
// kGenesis. append() holds an exclusive flock on the file while it reads the last line and
// writes the new one with a single write() and an fsync, so concurrent stages (make -j) never
// interleave or fork the chain.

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
  // line as written. Throws if the log's last line is torn or not a chained event.
  nlohmann::json append(nlohmann::json event) const;

  struct Line {
    std::size_t number;                   // 1-based
    std::string text;                     // without the newline
    std::optional<nlohmann::json> event;  // nullopt when the line is not a JSON object
  };
  // Every line; `torn_tail` is set when the file does not end with a newline.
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
nlohmann::json finished(const std::string& run, const std::string& stage, const std::string& key,
                        const std::string& path, const std::string& content_hash,
                        double wall_seconds);
nlohmann::json failed(const std::string& run, const std::string& stage, const std::string& key,
                      const std::string& error);
nlohmann::json rendered(const std::string& figure, const std::string& figure_sha256,
                        const std::vector<std::string>& input_keys);
}  // namespace events

}  // namespace fj::store
