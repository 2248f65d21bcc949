// Every claim row, in the order of SPEC §6; each claim's rule is in a file of its own.

#include "report/Claims.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "report/OnsetSection.h"

namespace fj::report {

namespace {

std::vector<ClaimRow> resting_on(std::vector<ClaimRow> rows, const RestsOn& on) {
  for (ClaimRow& r : rows) r.rests_on = on;
  return rows;
}

std::vector<ClaimRow> using_states(std::vector<ClaimRow> rows, const std::vector<UsedState>& states) {
  for (ClaimRow& r : rows) r.states = states;
  return rows;
}

// The saved states behind each fit and figure group, once each.
std::vector<UsedState> unique(std::vector<UsedState> v) {
  std::sort(v.begin(), v.end(), [](const UsedState& a, const UsedState& b) {
    return a.sample != b.sample ? a.sample < b.sample : a.phi < b.phi;
  });
  v.erase(std::unique(v.begin(), v.end(),
                      [](const UsedState& a, const UsedState& b) {
                        return a.sample == b.sample && std::fabs(a.phi - b.phi) <= 1e-9;
                      }),
          v.end());
  return v;
}

std::vector<UsedState> scaling_states(const ReportData& d) {
  std::vector<UsedState> v;
  if (!d.scaling) return v;
  const Scaling& s = *d.scaling;
  for (std::size_t k = 0; k < s.point_sample.size() && k < s.point_reason.size(); ++k)
    if (s.point_reason[k] == 0.0) v.push_back({s.point_sample[k], s.point_phi[k]});
  return unique(v);
}

std::vector<UsedState> g0_states(const ReportData& d) {
  std::vector<UsedState> v;
  if (d.g0)
    for (const G0State& s : d.g0->used) v.push_back({s.sample, s.phi});
  return unique(v);
}

std::vector<UsedState> omega_states(const ReportData& d) {
  std::vector<UsedState> v;
  for (const Shear& s : d.omega) v.push_back({s.sample, s.phi});
  return unique(v);
}

}  // namespace

std::vector<Phic> ReportData::every_phic() const {
  std::vector<Phic> all;
  for (const auto* g : {&jump_phic, &omega_phic, &mu_phic, &protocol_phic})
    all.insert(all.end(), g->begin(), g->end());
  return all;
}

std::vector<ClaimRow> all_claims(const ReportData& d) {
  // Claims 1, 2 and 6 are G at a fixed phi (no phi_c, no finite-size row); phic_rows sets its own.
  std::set<double> scaling_mu;
  if (d.scaling) scaling_mu.insert(d.scaling->point_mu.begin(), d.scaling->point_mu.end());
  const RestsOn jump{{"phi_c"}, {d.jump_mu.value_or(NAN)}};
  const RestsOn scaling{{"phi_c"}, {scaling_mu.begin(), scaling_mu.end()}};
  const RestsOn g0{{"G0", "phi_c"}, {}, true}, a{{"a", "phi_c"}, {}, true};
  std::vector<ClaimRow> rows;
  // Claims 4-7 use saved states near phi_c: each row lists them, and a row whose states lie in
  // an onset window is not on one branch (claim 3 applies the rule to its own fitted states).
  const std::vector<UsedState> g0_used = g0_states(d);
  const OnsetWindows windows = onset_windows(d.every_phic(), d.statics);
  for (auto part : {claim1_rows(d), claim2_rows(d), resting_on(claim3_rows(d), jump),
                    using_states(resting_on(scaling_rows(d), scaling), scaling_states(d)),
                    using_states(resting_on(claim5_g0_rows(d), g0), g0_used), phic_rows(d),
                    using_states(claim6_rows(d), omega_states(d)),
                    using_states(resting_on(exponent_rows(d), a), g0_used)}) {
    for (ClaimRow& r : part) flag_non_monotone_onset(r, windows);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  return rows;
}

}  // namespace fj::report
