#pragma once
// The report's rows: pure functions from the rows read off the artifacts (Rows.h) to claim rows
// with a verdict (Verdict.h). Each claim is a small rule, in a file of its own: select the data,
// reduce them to a statistic with its error, judge it against the paper's band; every number
// the rules use is in Thresholds.h. Each row says in `how` which rule made the number, in
// `method` where our protocol differs from the paper's, and lists the artifacts it used.

#include <string>
#include <vector>

#include "report/Rows.h"
#include "report/Verdict.h"

namespace fj::report {

// What a row's number rests on, for "Where each deviation points" (Attribution.h): the
// quantities of the finite-size table it is built from ("phi_c", "Z0", "G0", "a") and the mu
// whose states it uses relative to phi_c (none: G at a fixed phi; every_mu: every mu of the
// protocol table).
struct RestsOn {
  std::vector<std::string> sizes;
  std::vector<double> mus;
  bool every_mu = false;
};

// A saved state a row's number uses: its sample (compress key) and phi.
struct UsedState {
  std::string sample;
  double phi = 0.0;
};

struct ClaimRow {
  std::string quantity, paper, ours;
  Verdict verdict;
  std::string how;                // which artifacts, which rule
  std::vector<std::string> keys;  // full keys of the artifacts used
  std::string method;             // where our protocol differs from the paper's (empty: same)
  RestsOn rests_on;               // set by all_claims (per group) and phic_rows (per mu)
  std::vector<UsedState> states;  // the saved states it uses (claims 4-7), for the onset flag
                                  // and the method's median (Attribution.h)
};

// Each reads its sections of ReportData (the groups that feed them: ReportData::sources).
// Claim 1 (linear_regime): ClaimLinearRegime.cpp.
std::vector<ClaimRow> claim1_rows(const ReportData& d);
// Claim 2 (linear_regime, loops, scaling's exclusions): ClaimSecondPlateau.cpp.
std::vector<ClaimRow> claim2_rows(const ReportData& d);
// Claim 3 (jump, jump_phic): ClaimJump.cpp.
std::vector<ClaimRow> claim3_rows(const ReportData& d);
// Claim 4 and the paper's b1, b2, c, A0 (scaling): ClaimScaling.cpp.
std::vector<ClaimRow> scaling_rows(const ReportData& d);
// Claim 5, G0 (g0): ClaimG0.cpp.
std::vector<ClaimRow> claim5_g0_rows(const ReportData& d);
// Claim 5, phi_c(mu) and Z0(mu) (mu_phic; jump_phic when it is empty): ClaimJammingPoint.cpp.
std::vector<ClaimRow> phic_rows(const ReportData& d);
// Claim 6 (omega): ClaimFrequency.cpp.
std::vector<ClaimRow> claim6_rows(const ReportData& d);
// Claim 7, a (g0), both of the paper's readings in one row: ClaimExponent.cpp.
std::vector<ClaimRow> exponent_rows(const ReportData& d);
// Every row, in the order of SPEC §6.
std::vector<ClaimRow> all_claims(const ReportData& d);

// The protocol table (ProtocolTable.cpp): phi_c and Z0 per (N, mu, relaxation rule, t_relax_min),
// mean and spread over samples, the relaxation per step below phi_c, and one sentence on how much
// they move with the protocol.
struct ProtocolRow {
  double disks = NAN;  // N of the chains (NaN: not read)
  double mu = 0, t_relax_min = 0;
  std::string rule = "cold";
  std::size_t samples = 0;
  double phi_c = 0, phi_c_spread = 0, z0 = 0, z0_spread = 0;
  // The mean over the samples that have one of the tau relaxed per step below phi_c; NaN: none.
  double relax_per_step = NAN;
  std::vector<std::string> keys;
};
std::vector<ProtocolRow> protocol_rows(const ReportData& d);

// Per (N, mu, rule) run at two t_relax_min or more: phi_c's change from the shortest to the longest,
// its error the two standard errors (spread / sqrt samples) in quadrature, resolved by the
// report's value rule (beyond k sigma, Student-t at the smaller samples - 1; one sample: never).
struct ProtocolShift {
  double disks = NAN;
  double mu = 0;
  std::string rule;
  double t_short = 0, t_long = 0;
  double shift = 0, error = NAN, dof = NAN, k = NAN;
  bool resolved = false;
};
std::vector<ProtocolShift> protocol_shifts(const std::vector<ProtocolRow>& rows);
// What the shifts show: in which direction phi_c moved at how many mu, and how many are resolved.
std::string protocol_sentence(const std::vector<ProtocolRow>& rows);

}  // namespace fj::report
