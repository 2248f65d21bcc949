// Every claim row, in the order of SPEC §6; each claim's rule is in a file of its own.

#include "report/Claims.h"

namespace fj::report {

std::vector<ClaimRow> all_claims(const ReportData& d) {
  std::vector<ClaimRow> rows;
  for (auto part : {claim1_rows(d), claim2_rows(d), claim3_rows(d), scaling_rows(d),
                    claim5_g0_rows(d), phic_rows(d), claim6_rows(d), exponent_rows(d)})
    rows.insert(rows.end(), part.begin(), part.end());
  return rows;
}

}  // namespace fj::report
