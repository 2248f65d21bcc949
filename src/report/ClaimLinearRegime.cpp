// Claim 1 (SPEC §6): in the linear regime G(mu > 0) is nearly independent of mu and larger than
// G(mu = 0), even as mu -> 0; at large gamma0 G(mu > 0) ~ G(mu = 0). Data: fig1.shear at
// fig1.phi, G of the last cycle, mean per (mu, gamma0) over samples (ClaimSupport grid_of).

#include <algorithm>
#include <cmath>
#include <tuple>

#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

std::vector<ClaimRow> claim1_rows(const ReportData& d) {
  const std::string qa = "[1] G(mu>0)/G(mu=0), linear regime (smallest gamma0)";
  const std::string qb = "[1] spread of G over mu > 0, linear regime";
  const std::string qc = "[1] G(mu>0)/G(mu=0) at the largest gamma0";
  const double band = threshold("ratio_band");
  const std::string how0 = "fig1.shear at phi = " +
                           (d.fig1_phi ? fmt(*d.fig1_phi) : std::string("any")) +
                           ": G of the last cycle, mean over samples per (mu, gamma0); error: "
                           "standard error over samples, or the change over the last cycle";
  const std::string method = differs(d.methods, kSize | kOmega);
  const std::vector<Shear> sh = at_phi(d.fig1, d.fig1_phi);
  if (sh.empty())
    return {absent_row(qa, "> 1 for every mu > 0", "fig1.shear", how0),
            absent_row(qb, "nearly independent of mu", "fig1.shear", how0),
            absent_row(qc, "~1", "fig1.shear", how0)};
  const Grid grid = grid_of(sh);
  const auto keys = keys_of(sh);
  if (!grid.count(0.0) || grid.size() < 2) {
    const Verdict v = !grid.count(0.0) ? not_tested("no mu = 0 shears")
                                        : not_resolved("no mu > 0 shears");
    return {make_row(qa, "> 1 for every mu > 0", "—", v, how0, keys, method),
            make_row(qb, "nearly independent of mu", "—", v, how0, keys, method),
            make_row(qc, "~1", "—", v, how0, keys, method)};
  }
  const auto& fl = grid.at(0.0);
  const double g_small = fl.begin()->first, g_large = fl.rbegin()->first;

  // A ratio to mu = 0 per mu > 0 at one gamma0, judged against `b`, all of them together.
  auto per_mu = [&](double gamma0, const Band& b, std::vector<Estimate>* g_values) {
    std::vector<Verdict> parts;
    std::vector<std::string> names;
    std::string list;
    for (const auto& [mu, cells] : grid) {
      if (mu == 0.0 || !cells.count(gamma0)) continue;
      const Estimate r = ratio(cells.at(gamma0), fl.at(gamma0));
      if (g_values) g_values->push_back(cells.at(gamma0));
      parts.push_back(judge(r, b));
      names.push_back(mu_text(mu));
      list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + fmt_pm(r);
    }
    return std::make_tuple(all_of(parts, names), list);
  };

  std::vector<ClaimRow> rows;
  std::vector<Estimate> g_lin_regime;
  const auto [va, la] = per_mu(g_small, band_above(1.0), &g_lin_regime);
  rows.push_back(make_row(qa + " = " + fmt(g_small), "> 1 for every mu > 0",
                          la.empty() ? "—" : la, la.empty() ? not_resolved("no mu > 0 at gamma0 = " + fmt(g_small)) : va,
                          how0 + "; rule: every ratio's 2σ interval above 1", keys, method));

  // The relative spread (max - min)/mean over mu > 0, with the errors of max and min; judged
  // below ratio_band only (it is >= 0 by construction, as claim 6's spread over omega).
  if (g_lin_regime.size() < 2) {
    rows.push_back(make_row(qb, "nearly independent of mu", "—",
                            not_resolved("fewer than 2 mu > 0"), how0, keys, method));
  } else {
    const auto by_value = [](const Estimate& a, const Estimate& b) { return a.value < b.value; };
    const auto [lo, hi] = std::minmax_element(g_lin_regime.begin(), g_lin_regime.end(), by_value);
    double sum = 0.0;
    for (const auto& e : g_lin_regime) sum += e.value;
    const double m = sum / static_cast<double>(g_lin_regime.size());
    const Estimate spread{(hi->value - lo->value) / m,
                          std::sqrt(hi->error * hi->error + lo->error * lo->error) / m,
                          std::min(hi->dof, lo->dof)};
    rows.push_back(make_row(qb, "nearly independent of mu (spread < " + fmt(band) + ")",
                            "(max - min)/mean = " + fmt_pm(spread) + " over " +
                                std::to_string(g_lin_regime.size()) + " mu",
                            judge(spread, band_below(band)),
                            how0 + "; at gamma0 = " + fmt(g_small) +
                                "; rule: the spread's 2σ interval below ratio_band",
                            keys, method));
  }

  // At the paper's largest gamma0 only: below it (1e-3 at mu = 0.01 is gamma0/gamma_c ~ 10) the
  // ratio is mid-crossover, and a verdict there would not be the paper's.
  const auto [vc, lc] = per_mu(g_large, band_pm(1.0, band), nullptr);
  const double paper_large = threshold("large_gamma0");
  const bool tested = g_large >= paper_large * (1 - 1e-9);
  rows.push_back(make_row(qc + " = " + fmt(g_large), "~1 (read as 1 ± " + fmt(band) + ") at gamma0 = " + fmt(paper_large),
                          lc.empty() ? "—" : lc,
                          !tested ? not_tested("largest gamma0 " + fmt(g_large) +
                                                 " < the paper's " + fmt(paper_large))
                          : lc.empty() ? not_resolved("no mu > 0 at gamma0 = " + fmt(g_large)) : vc,
                          how0 + "; rule: every ratio's 2σ interval within 1 ± ratio_band", keys,
                          method));
  return rows;
}

}  // namespace fj::report
