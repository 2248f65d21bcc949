#pragma once
// The report's finite-size table (issue 14): phi_c, Z0, G0 and a per mu at every N of the
// finite_size product, the paper's reading beside them, and per row whether the value still
// moves between the two largest N (threshold finite_size_sigma).

#include <string>
#include <vector>

#include "analysis/FiniteSize.h"

namespace fj::report {

// Markdown: the section's table and its reading; a sentence saying it was not run when empty.
std::string finite_size_section(const std::vector<analysis::SizePoint>& points);

}  // namespace fj::report
