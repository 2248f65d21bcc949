#pragma once
// Where each deviation points (issue 14): for every claim row that deviates, what the report's
// three other tables say about what it rests on, and which of them the data point to:
//  - finite size: the finite-size table's change between the two largest N of the quantities
//    the claim rests on (phi_c, Z0, G0, a at its mu), beyond its 2σ interval (Student-t at its dof);
//  - protocol: phi_c's shift between t_relax_min values at its mu, beyond its 2σ interval
//    (the protocol table's own rule, report/Claims.h protocol_shifts);
//  - method: where our method differs from the paper's (the row's last column), how far the
//    dynamic G of the same saved states is from G_static (median |G/G_static - 1| over the
//    rigid states the claim uses, at its mu or at Fig 1's phi, above ratio_band).
// A row names none of them when the tables rule them out or cannot test them.

#include <string>
#include <vector>

#include "analysis/FiniteSize.h"
#include "report/Claims.h"
#include "report/StaticComparison.h"

namespace fj::report {

struct Evidence {
  std::string text;
  bool points = false;  // the table says this cause moves the claim's quantity
};

struct Attribution {
  std::string quantity;
  Evidence finite_size, protocol, method;
  std::string points_to;  // "finite size, protocol", or "none of the three"
};

std::vector<Attribution> attribute(const std::vector<ClaimRow>& claims, const ReportData& d,
                                   const std::vector<ProtocolRow>& protocol,
                                   const std::vector<StaticComparison>& statics,
                                   const std::vector<analysis::SizePoint>& sizes);

// Markdown: the section (nothing when no row deviates).
std::string attribution_section(const std::vector<Attribution>& rows);

}  // namespace fj::report
