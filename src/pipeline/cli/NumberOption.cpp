#include "pipeline/cli/NumberOption.h"

#include <stdexcept>

#include "params/Number.h"

namespace fj::pipeline {

namespace {

std::string range_error(const std::string& text, const params::Range& range) {
  return "'" + text + "' is out of range: allowed " + range.text();
}

// Decimal digits with an optional sign, no leading zeros: the spellings on which CLI11's
// strtoll(base 0) and params::parse_integer agree.
bool plain_decimal(const std::string& s) {
  const std::size_t start = !s.empty() && (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (start == s.size()) return false;
  for (std::size_t k = start; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  return s[start] != '0' || s.size() == start + 1;
}

}  // namespace

CLI::Validator real_in(const params::Range& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<double> v = params::parse_real(text);
        if (!v) return "'" + text + "' is not a finite number";
        if (!range.contains(*v)) return range_error(text, range);
        return {};
      },
      "in " + range.text(), "real_in");
}

CLI::Validator integer_in(const params::Range& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const std::optional<std::int64_t> v = params::parse_integer(text);
        if (!v || !plain_decimal(text)) return "'" + text + "' is not a decimal integer";
        if (!range.contains(static_cast<double>(*v))) return range_error(text, range);
        return {};
      },
      "in " + range.text(), "integer_in");
}

const params::Range& range_of(const std::string& key) {
  static const params::Schema stage_keys(params::stage_rules());
  const params::Rule* rule = stage_keys.find(key);
  if (rule == nullptr) throw std::logic_error("range_of: no params key " + key);
  return rule->range;
}

}  // namespace fj::pipeline
