#pragma once
// The rules a params file is checked against: every key the pipeline knows, its type, its
// allowed range, its default, and what it means. One table for all stages and presets, so that a
// key has one meaning everywhere: the stages' keys (PipelineSchema.cpp) joined with the keys each
// product owns in its own file (products::pipeline_schema()).

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fj::params {

class Params;

// kName: [A-Za-z][A-Za-z0-9_-]*, not "store" (it names a folder of the results root and
// appears in make rules).
enum class Kind { kInteger, kReal, kChoice, kName, kRealList, kIntegerList };

struct Range {
  double lo, hi;
  bool lo_inclusive, hi_inclusive;
  bool contains(double v) const;
  std::string text() const;  // "(0, 0.95)", "[1, inf)"
};

struct Rule {
  std::string key;  // dotted path, e.g. "compress.delta_phi"
  Kind kind;
  Range range;                       // for numbers and the elements of lists
  std::vector<std::string> choices;  // for kChoice
  std::optional<std::string> fallback;  // the default, as YAML text; none: required
  std::string help;
  bool even = false;  // integers that must be even (N)
  bool may_be_empty = false;  // lists: [] is a value (an optional comparison left out)
};

// What a rule between keys found: `where` is the origin of the value at fault (file:line,
// "--set key=value", "default"); a finding that is not refused is a warning (Params::warnings).
struct KeyFinding {
  std::string where, what;
  bool refused = true;
};
// A rule between keys (a key read only when another has some value, a step that must be a
// multiple of another): checked by Params once every value is known, wherever params are
// loaded (plan and every stage alike). Its reads are not a stage's reads.
using KeyRule = std::function<void(const Params&, std::vector<KeyFinding>&)>;

class Schema {
 public:
  explicit Schema(std::vector<Rule> rules, std::vector<KeyRule> between = {});
  const Rule* find(const std::string& key) const;
  const std::vector<Rule>& rules() const { return rules_; }
  const std::vector<KeyRule>& between() const { return between_; }
  // The known key nearest to `key` by edit distance (for "did you mean").
  std::string closest(const std::string& key) const;

 private:
  std::vector<Rule> rules_;
  std::vector<KeyRule> between_;
};

// The keys the stages read (model, integrator, relax, generate, compress, shear, linear, fit, ...)
// and the rules between keys (PipelineRules.cpp). A params file is checked against these and the
// products' keys together: products::pipeline_schema().
std::vector<Rule> stage_rules();
std::vector<KeyRule> pipeline_key_rules();

}  // namespace fj::params
