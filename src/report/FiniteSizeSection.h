#pragma once
// The report's finite-size table (issue 14): phi_c, Z0, G0 and a per mu at every N of the
// finite_size product, the paper's reading beside them, and per row whether the value still
// moves between the two largest N (threshold finite_size_sigma).

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analysis/FiniteSize.h"

namespace fj::report {

// Markdown: the section's table and its reading; a sentence saying it was not run when empty.
std::string finite_size_section(const std::vector<analysis::SizePoint>& points);

// The change of one quantity of the table ("phi_c", "Z0", "G0" or "a") at `mu` from the second
// largest to the largest N, in units of its sigma (the two errors in quadrature): it still moves
// with N above finite_size_sigma. Empty when the table has no such row (fewer than two N, mu
// not in every N, the quantity not finite at both).
struct SizeChange {
  double change = NAN, sigmas = NAN;
  double dof = NAN, k = NAN;  // the change's dof and its 2σ factor (Student-t)
  bool moves = false;         // sigmas > k
};
std::optional<SizeChange> size_change(const std::vector<analysis::SizePoint>& points, double mu,
                                      const std::string& quantity);

}  // namespace fj::report
