#pragma once
// A params file, checked strictly against the schema (Schema.h): every key must be known, every
// value of the right type and in range, or loading fails with the file, the line, the key and
// the allowed range, before any work is done. `--set key=value` overrides are checked the same
// way. Keys the file leaves out take the schema's default; a required key left out is an error.
// Then the rules between keys (params/PipelineRules.cpp) are checked, each naming where every
// value it speaks of came from.
// Strict means: a key given twice, a number written in quotes ("64") and a file that is not a
// small regular file are refused too, never resolved by a rule of thumb.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "params/Schema.h"

namespace fj::params {

// Bad input: the stages exit with code 2 on it. what() lists every problem, one per line.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A double as a YAML scalar in shortest round-trip scientific form: the spelling resolved()
// uses, for values a stage adds to its key from its own command line.
YAML::Node real_value(double v);
// The same spelling as text (1e-07, 8.7e-01): for command lines and manifests.
std::string real_text(double v);

class Params {
 public:
  // A params file is a page of keys; anything larger is refused unread (and anything that is not
  // a regular file: /dev/zero, a FIFO).
  static constexpr std::uintmax_t kMaxFileBytes = 1 << 20;  // the message says "1 MiB"
  // `schema`: the pipeline's is products::pipeline_schema() (the stages' keys and the products').
  static Params load(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                     const Schema& schema);
  // The same from text; `source` names it in messages.
  static Params parse(const std::string& text, const std::string& source,
                      const std::vector<std::string>& overrides, const Schema& schema);

  double real(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;  // kChoice and kName
  const std::vector<double>& reals(const std::string& key) const;
  const std::vector<std::int64_t>& integers(const std::string& key) const;

  // The values of `keys` as a YAML map nested along the dots, typed by the schema (a real is
  // always a double, so 0.1, 1e-1 and 1.0e-1 are one value): what a stage puts into its key.
  YAML::Node resolved(const std::vector<std::string>& keys) const;
  // Where a value came from: "file:line", "--set", or "default".
  const std::string& origin(const std::string& key) const;
  // Every key read so far by real(), integer(), text(), reals() or integers(), by this object or
  // any copy of it (resolved() is not a read): what a stage must have in its key
  // (pipeline::unkeyed_reads).
  std::set<std::string> reads() const;
  const std::string& source() const { return source_; }
  const Schema& schema() const { return *schema_; }
  // What the rules between keys (Schema::between) accepted with a word: e.g. a preset's rest
  // tolerances carried unread when the command line chose the cold rule. The stages print them.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Value {
    Kind kind;
    double real = 0.0;
    std::int64_t integer = 0;
    std::string text;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
    std::string origin;
  };
  const Value& get(const std::string& key, Kind kind) const;
  void note_read(const std::string& key) const;

  struct Reads {
    std::mutex mutex;
    std::set<std::string> keys;
  };

  std::string source_;
  const Schema* schema_ = nullptr;
  std::map<std::string, Value> values_;
  std::vector<std::string> warnings_;
  std::shared_ptr<Reads> reads_ = std::make_shared<Reads>();  // shared by copies
};

}  // namespace fj::params
