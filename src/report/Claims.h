#pragma once
// The report's rows: pure functions from the rows read off the artifacts (Rows.h) to claim rows
// with a verdict (Verdict.h). One function per claim of SPEC §6 or number of the paper; each says
// in `how` which rule made the number and lists the artifacts it used.

#include <string>
#include <vector>

#include "report/Rows.h"
#include "report/Verdict.h"

namespace fj::report {

struct ClaimRow {
  std::string quantity, paper, ours;
  Verdict verdict;
  std::string how;                // which artifacts, which rule
  std::vector<std::string> keys;  // full keys of the artifacts used
};

// Tolerances of the approximate statements ("~", "almost", "nearly"), docs/report.md.
inline constexpr double kRelativeTolerance = 0.10;  // ratios ~ 1, spreads "independent"
inline constexpr double kPlateauTolerance = 0.05;   // G within 5% of G(mu = 0): fit.plateau_rtol
inline constexpr double kPhicReading = 0.005;       // "phi_c ~ 0.84": half the last digit
inline constexpr double kZ0Reading = 0.2;           // "Z0 from ~4"
inline constexpr double kExponentReading = 0.1;     // "G'' ~ omega", "G ~ dphi", "a ~ 1/2"
inline constexpr double kJumpFraction = 0.10;       // a jump is >= 10% of G at the top phi

// Claim 4 and the paper's numbers b1, b2, c, A0 (fig4.scaling).
std::vector<ClaimRow> scaling_rows(const ReportData& d);
// a (paper 0.52 +- 0.01) and claim 7 (a ~ 1/2), from fig5.g0.
std::vector<ClaimRow> exponent_rows(const ReportData& d);
// phi_c(mu), Z0(mu) per mu (S5.phic; fig3.phic when S5 is absent).
std::vector<ClaimRow> phic_rows(const ReportData& d);
// Claim 1 (fig1.shear).
std::vector<ClaimRow> claim1_rows(const ReportData& d);
// Claim 2 (fig1.shear, fig2.shear loops, fig4.scaling exclusions).
std::vector<ClaimRow> claim2_rows(const ReportData& d);
// Claim 3 (fig3.shear, fig3.phic).
std::vector<ClaimRow> claim3_rows(const ReportData& d);
// Claim 5 (fig5.g0, S5.phic).
std::vector<ClaimRow> claim5_rows(const ReportData& d);
// Claim 6 (S1.shear): G'' ~ omega, G independent of omega below 1e-2.
std::vector<ClaimRow> claim6_rows(const ReportData& d);
// Every row, in the order of SPEC §6.
std::vector<ClaimRow> all_claims(const ReportData& d);

// The protocol table: phi_c and Z0 per (mu, t_relax_min), mean and spread over samples.
struct ProtocolRow {
  double mu = 0, t_relax_min = 0;
  std::size_t samples = 0;
  double phi_c = 0, phi_c_spread = 0, z0 = 0, z0_spread = 0;
  std::vector<std::string> keys;
};
std::vector<ProtocolRow> protocol_rows(const ReportData& d);
// One sentence on how much phi_c and Z0 move with t_relax_min.
std::string protocol_sentence(const std::vector<ProtocolRow>& rows);

}  // namespace fj::report
