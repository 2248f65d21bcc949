// The protocol table (SPEC §4): phi_c and Z0 per (N, mu, relaxation rule, t_relax_min) over
// mu_phic and protocol_phic, mean and sample spread, the mean relaxation per step below phi_c,
// and one sentence on how much they move.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "analysis/LineFit.h"
#include "report/Claims.h"
#include "report/Stats.h"

namespace fj::report {

namespace {
// N as a map key: NaN (not read) orders before every N instead of breaking the order.
double disks_key(double disks) { return std::isfinite(disks) ? disks : -1.0; }
}  // namespace

std::vector<ProtocolRow> protocol_rows(const ReportData& d) {
  std::map<std::tuple<double, double, std::string, double>, std::vector<const Phic*>> groups;
  for (const auto* v : {&d.mu_phic, &d.protocol_phic})
    for (const auto& f : *v) groups[{disks_key(f.disks), f.mu, f.rule, f.t_relax_min}].push_back(&f);
  std::vector<ProtocolRow> rows;
  for (const auto& [k, fs] : groups) {
    std::vector<double> pc, z, relax;
    ProtocolRow r;
    r.disks = fs.front()->disks;
    r.mu = std::get<1>(k);
    r.rule = std::get<2>(k);
    r.t_relax_min = std::get<3>(k);
    r.samples = fs.size();
    std::set<std::string> seen;
    for (const Phic* f : fs) {
      if (!seen.insert(f->key).second) continue;
      pc.push_back(f->phi_c);
      z.push_back(f->z0);
      if (std::isfinite(f->relax_per_step)) relax.push_back(f->relax_per_step);
      r.keys.push_back(f->key);
    }
    r.samples = pc.size();
    r.phi_c = mean(pc);
    r.phi_c_spread = spread(pc);
    r.z0 = mean(z);
    r.z0_spread = spread(z);
    r.relax_per_step = mean(relax);
    rows.push_back(r);
  }
  return rows;
}

std::vector<ProtocolShift> protocol_shifts(const std::vector<ProtocolRow>& rows) {
  std::map<std::tuple<double, double, std::string>, std::vector<const ProtocolRow*>> groups;
  for (const auto& r : rows) groups[{disks_key(r.disks), r.mu, r.rule}].push_back(&r);
  std::vector<ProtocolShift> out;
  for (const auto& [k, rs] : groups) {
    if (rs.size() < 2) continue;
    const auto [lo, hi] = std::minmax_element(rs.begin(), rs.end(), [](const auto* a, const auto* b) {
      return a->t_relax_min < b->t_relax_min;
    });
    const ProtocolRow& a = **lo;
    const ProtocolRow& b = **hi;
    ProtocolShift p;
    p.disks = a.disks;
    p.mu = std::get<1>(k);
    p.rule = std::get<2>(k);
    p.t_short = a.t_relax_min;
    p.t_long = b.t_relax_min;
    p.shift = b.phi_c - a.phi_c;
    if (a.samples >= 2 && b.samples >= 2) {
      const double se_a = a.phi_c_spread / std::sqrt(static_cast<double>(a.samples));
      const double se_b = b.phi_c_spread / std::sqrt(static_cast<double>(b.samples));
      p.error = std::hypot(se_a, se_b);
      p.dof = static_cast<double>(std::min(a.samples, b.samples) - 1);
      p.k = analysis::coverage_factor(p.dof);
      p.resolved = p.error > 0.0 && std::fabs(p.shift) > p.k * p.error;
    }
    out.push_back(p);
  }
  return out;
}

std::string protocol_sentence(const std::vector<ProtocolRow>& rows) {
  std::set<std::pair<std::string, double>> ts;
  for (const auto& r : rows) ts.insert({r.rule, r.t_relax_min});
  if (ts.size() < 2)
    return "Only one relaxation protocol was run in this preset, so the protocol dependence is "
           "not shown here (not run in this preset).";
  const std::vector<ProtocolShift> shifts = protocol_shifts(rows);
  if (shifts.empty()) return "No value of mu was run under more than one t_relax_min of one rule.";
  std::size_t rose = 0, resolved = 0, unknown = 0;
  double lo = INFINITY, hi = -INFINITY, k_max = 0.0;
  std::string resolved_list;
  for (const auto& p : shifts) {
    rose += p.shift > 0.0;
    lo = std::min(lo, p.shift);
    hi = std::max(hi, p.shift);
    unknown += !std::isfinite(p.k);
    if (std::isfinite(p.k)) k_max = std::max(k_max, p.k);
    if (p.resolved) {
      ++resolved;
      resolved_list += (resolved_list.empty() ? "" : ", ") + std::string("mu = ") + fmt(p.mu) + " (" +
                       fmt(p.shift / p.error) + "σ)";
    }
  }
  const std::size_t n = shifts.size();
  std::string s = "From the shortest to the longest t_relax_min, phi_c ";
  if (rose == n) s += "rose at every one of the " + std::to_string(n) + " (mu, rule)";
  else if (rose == 0) s += "fell at every one of the " + std::to_string(n) + " (mu, rule)";
  else s += "rose at " + std::to_string(rose) + " and fell at " + std::to_string(n - rose) + " of the " +
            std::to_string(n) + " (mu, rule)";
  s += ", by " + fmt(lo) + " to " + fmt(hi) + ". ";
  if (resolved > 0)
    s += "Resolved beyond its 2σ interval (Student-t at the samples' dof) at " + std::to_string(resolved) +
         " of them: " + resolved_list + ": the packings depend on the relaxation protocol.";
  else if (unknown == n)
    s += "Every protocol has a single sample, so no shift has an error: not resolved at this size.";
  else
    s += "No single shift is resolved beyond its 2σ interval (Student-t at the samples' dof, up to " +
         fmt(k_max) + "σ)" + (rose == n || rose == 0 ? ", though every one points the same way." : ".");
  return s;
}

}  // namespace fj::report
