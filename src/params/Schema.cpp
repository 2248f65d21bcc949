#include "params/Schema.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fj::params {

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = lo_inclusive ? v >= lo : v > lo;
  const bool below = hi_inclusive ? v <= hi : v < hi;
  return above && below;
}

std::string Range::text() const {
  auto num = [](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
    std::ostringstream s;
    s << v;
    return s.str();
  };
  std::string t(lo_inclusive ? "[" : "(");  // appended piecewise: "x" + string trips GCC 12's
  t += num(lo);                             // -Wrestrict false positive
  t += ", ";
  t += num(hi);
  t += hi_inclusive ? "]" : ")";
  return t;
}

Schema::Schema(std::vector<Rule> rules, std::vector<KeyRule> between)
    : rules_(std::move(rules)), between_(std::move(between)) {
  std::sort(rules_.begin(), rules_.end(),
            [](const Rule& a, const Rule& b) { return a.key < b.key; });
  for (std::size_t k = 1; k < rules_.size(); ++k)
    if (rules_[k].key == rules_[k - 1].key)
      throw std::logic_error("schema lists " + rules_[k].key + " twice");
}

const Rule* Schema::find(const std::string& key) const {
  auto it = std::lower_bound(rules_.begin(), rules_.end(), key,
                             [](const Rule& r, const std::string& k) { return r.key < k; });
  return it != rules_.end() && it->key == key ? &*it : nullptr;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string Schema::closest(const std::string& key) const {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const Rule& r : rules_) {
    const std::size_t d = edit_distance(key, r.key);
    if (d < best_d) best_d = d, best = r.key;
  }
  return best;
}

}  // namespace fj::params
