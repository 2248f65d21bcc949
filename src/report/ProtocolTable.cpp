// The protocol table (SPEC §4): phi_c and Z0 per (mu, relaxation rule, t_relax_min) over S5.phic
// and trelax.phic, mean and sample spread, and one sentence on how much they move.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "report/Claims.h"
#include "report/Stats.h"

namespace fj::report {

std::vector<ProtocolRow> protocol_rows(const ReportData& d) {
  std::map<std::tuple<double, std::string, double>, std::vector<const Phic*>> groups;
  for (const auto* v : {&d.s5, &d.trelax})
    for (const auto& f : *v) groups[{f.mu, f.rule, f.t_relax_min}].push_back(&f);
  std::vector<ProtocolRow> rows;
  for (const auto& [k, fs] : groups) {
    std::vector<double> pc, z;
    ProtocolRow r;
    r.mu = std::get<0>(k);
    r.rule = std::get<1>(k);
    r.t_relax_min = std::get<2>(k);
    r.samples = fs.size();
    std::set<std::string> seen;
    for (const Phic* f : fs) {
      if (!seen.insert(f->key).second) continue;
      pc.push_back(f->phi_c);
      z.push_back(f->z0);
      r.keys.push_back(f->key);
    }
    r.samples = pc.size();
    r.phi_c = mean(pc);
    r.phi_c_spread = spread(pc);
    r.z0 = mean(z);
    r.z0_spread = spread(z);
    rows.push_back(r);
  }
  return rows;
}

std::string protocol_sentence(const std::vector<ProtocolRow>& rows) {
  std::set<std::pair<std::string, double>> ts;
  for (const auto& r : rows) ts.insert({r.rule, r.t_relax_min});
  if (ts.size() < 2)
    return "Only one relaxation protocol was run in this preset, so the protocol dependence is "
           "not shown here (not run in this preset).";
  // Per mu: the largest change of phi_c and Z0 between protocols, against the spread.
  std::map<double, std::vector<const ProtocolRow*>> by_mu;
  for (const auto& r : rows) by_mu[r.mu].push_back(&r);
  std::string worst_mu;
  double worst = -1.0, worst_z = 0.0, worst_sp = 0.0;
  bool single = false;  // a group of one sample: no spread to compare with
  for (const auto& [mu, rs] : by_mu) {
    if (rs.size() < 2) continue;
    for (const auto* r : rs) single = single || r->samples < 2;
    double lo = INFINITY, hi = -INFINITY, zlo = INFINITY, zhi = -INFINITY, sp = 0.0;
    for (const auto* r : rs) {
      lo = std::min(lo, r->phi_c);
      hi = std::max(hi, r->phi_c);
      zlo = std::min(zlo, r->z0);
      zhi = std::max(zhi, r->z0);
      sp = std::max(sp, r->phi_c_spread);
    }
    if (hi - lo > worst) {
      worst = hi - lo;
      worst_mu = fmt(mu);
      worst_z = zhi - zlo;
      worst_sp = sp;
    }
  }
  if (worst < 0.0) return "No value of mu was run under more than one protocol.";
  if (single)
    return "Across protocols the largest shift of phi_c is " + fmt(worst) + " (at mu = " + worst_mu +
           ", with Z0 moving by " + fmt(worst_z) +
           "), but some (mu, protocol) have a single sample, so the sample spread is unknown "
           "and the protocol dependence is not resolved at this size.";
  return "Across protocols the largest shift of phi_c is " + fmt(worst) + " (at mu = " + worst_mu +
         ", with Z0 moving by " + fmt(worst_z) + "), against a sample spread of up to " + fmt(worst_sp) +
         (worst > 2.0 * worst_sp ? ": the packings depend on the relaxation protocol."
                                 : ": within the sample spread, no protocol dependence resolved.");
}

}  // namespace fj::report
