#pragma once
// Fit results: named scalars with their standard errors (e.g. b1 = 1.00 +- 0.02), plus the
// fit's own numbers (chi2, dof, converged) as named scalars whose error is NaN. Stored as
// <group>/<name>/{value, error} scalar datasets; the group attribute `names` keeps the order,
// and each value's group <group>/<name> carries its `unit`.

#include <string>
#include <vector>

#include "store/Content.h"

namespace fj::store {

struct FitValue {
  std::string name;
  double value;
  double error;
};

struct FitResult {
  std::vector<FitValue> values;

  void add(const std::string& name, double value, double error) {
    values.push_back({name, value, error});
  }
  const FitValue& at(const std::string& name) const;
};

// `units` names the unit of every value, and only of values (std::logic_error otherwise).
void put_fit(Content& content, const std::string& group, const FitResult& fit, const Units& units);
FitResult get_fit(const Content& content, const std::string& group);

}  // namespace fj::store
