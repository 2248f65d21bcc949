// Every claim row, in the order of SPEC §6; each claim's rule is in a file of its own.

#include "report/Claims.h"

#include <cmath>
#include <set>

namespace fj::report {

namespace {

std::vector<ClaimRow> resting_on(std::vector<ClaimRow> rows, const RestsOn& on) {
  for (ClaimRow& r : rows) r.rests_on = on;
  return rows;
}

}  // namespace

std::vector<ClaimRow> all_claims(const ReportData& d) {
  // Claims 1, 2 and 6 are G at a fixed phi (no phi_c, no finite-size row); phic_rows sets its own.
  std::set<double> scaling_mu;
  if (d.scaling) scaling_mu.insert(d.scaling->point_mu.begin(), d.scaling->point_mu.end());
  const RestsOn fig3{{"phi_c"}, {d.fig3_mu.value_or(NAN)}};
  const RestsOn fig4{{"phi_c"}, {scaling_mu.begin(), scaling_mu.end()}};
  const RestsOn g0{{"G0", "phi_c"}, {}, true}, a{{"a", "phi_c"}, {}, true};
  std::vector<ClaimRow> rows;
  for (auto part : {claim1_rows(d), claim2_rows(d), resting_on(claim3_rows(d), fig3),
                    resting_on(scaling_rows(d), fig4), resting_on(claim5_g0_rows(d), g0),
                    phic_rows(d), claim6_rows(d), resting_on(exponent_rows(d), a)})
    rows.insert(rows.end(), part.begin(), part.end());
  return rows;
}

}  // namespace fj::report
