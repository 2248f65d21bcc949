// Claim 1 (SPEC §6): in the linear regime G(mu > 0) is nearly independent of mu and larger than
// G(mu = 0), even as mu -> 0; at large gamma0 G(mu > 0) ~ G(mu = 0). Data: the linear_regime
// shears at linear_regime_phi, G of the last cycle, mean per (mu, gamma0) over samples
// (ClaimSupport grid_of).

#include <algorithm>
#include <cmath>
#include <tuple>

#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

const std::string kLargeQuantity = "[1] G(mu>0)/G(mu=0) falls toward 1 as gamma0 grows (nonlinear regime)";
const std::string kLargePaper = "almost identical in the nonlinear regime (no gamma0 given)";

// Claim 1 at large gamma0, as the paper says it: the ratio to mu = 0 falls toward 1 as gamma0
// grows into the nonlinear regime (the paper names no gamma0, so there is no test point of
// ours). Per mu > 0, over the gamma0 the two share: it must fall (largest against smallest
// gamma0); it reaches 1 ± ratio_band (our band) at the largest gamma0 measured: reproduced;
// outside the band while its last step still falls beyond its errors: not resolved (the grid
// ends before the ratio settles); outside it and no longer falling, or never falling: deviates.
// Judged only when the largest gamma0 is in mu = 0's nonlinear regime (G below linear_fraction
// of its smallest-gamma0 value). The row names the frequency: omega moves G there.
ClaimRow large_amplitude_row(const Grid& grid, const Methods& methods, const std::string& how0,
                             const std::vector<std::string>& keys, const std::string& method) {
  const double band = threshold("ratio_band");
  const std::string paper = kLargePaper + ": falls to ~1 (" + our_reading(band_pm(1.0, band)) + ")";
  const std::string how =
      how0 + "; per mu > 0 the ratio at every gamma0 shared with mu = 0; rule: it falls (largest "
             "against smallest gamma0, 2σ), and at the largest gamma0 lies within 1 ± ratio_band "
             "(reproduced), outside it while the last step still falls beyond 2σ (not resolved), "
             "or outside it and no longer falling (deviates); judged when the largest gamma0 is "
             "in mu = 0's nonlinear regime (G < linear_fraction of its smallest-gamma0 value)";
  const auto& fl = grid.at(0.0);
  const double g_small = fl.begin()->first, g_large = fl.rbegin()->first;
  const std::string at_omega =
      std::isfinite(methods.omega) ? " at omega = " + fmt(methods.omega) : std::string();
  const double linear = threshold("linear_fraction");
  if (fl.size() < 2 || !(fl.at(g_large).value < linear * fl.at(g_small).value))
    return make_row(kLargeQuantity, paper, "—",
                    not_tested("the largest gamma0 " + fmt(g_large) + " is in mu = 0's linear regime"),
                    how, keys, method);
  std::vector<Verdict> parts;
  std::vector<std::string> names;
  std::string list;
  for (const auto& [mu, cells] : grid) {
    if (mu == 0.0) continue;
    std::vector<std::pair<double, Estimate>> r;  // gamma0 -> ratio, ascending
    for (const auto& [gamma0, g] : cells)
      if (fl.count(gamma0)) r.emplace_back(gamma0, ratio(g, fl.at(gamma0)));
    if (r.size() < 2) continue;
    const Estimate& last = r.back().second;
    const Estimate fall = difference(last, r.front().second);
    const Estimate step = difference(last, r[r.size() - 2].second);
    const Verdict falls = judge(fall, band_below(0.0)), at_end = judge(last, band_pm(1.0, band));
    const Verdict still_falling = judge(step, band_below(0.0));
    std::string seq;
    for (const auto& [gamma0, e] : r) seq += (seq.empty() ? "" : ", ") + fmt(e.value) + " (" + fmt(gamma0) + ")";
    list += (list.empty() ? "" : "; ") + mu_text(mu) + at_omega + ": " + seq + "; at the largest gamma0 " +
            fmt(r.back().first) + ": " + fmt_pm(last) + ", last step " + fmt_pm(step);
    names.push_back(mu_text(mu));
    if (falls.outcome == Outcome::kDeviates)
      parts.push_back(deviates("rises from " + fmt(r.front().first) + " to " + fmt(r.back().first)));
    else if (falls.outcome != Outcome::kReproduced)
      parts.push_back(not_resolved("no fall resolved: " + falls.detail));
    else if (at_end.outcome == Outcome::kReproduced)
      parts.push_back(reproduced("falls to " + at_end.detail));
    else if (at_end.outcome == Outcome::kDeviates && still_falling.outcome == Outcome::kReproduced)
      parts.push_back(not_resolved("still falling at the largest gamma0 " + fmt(r.back().first) +
                                   " (" + at_end.detail + "): the grid ends before the ratio settles"));
    else if (at_end.outcome == Outcome::kDeviates)
      parts.push_back(deviates("no longer falling outside the band: " + at_end.detail));
    else
      parts.push_back(not_resolved(at_end.detail));
  }
  if (parts.empty())
    return make_row(kLargeQuantity, paper, "—", not_resolved("no mu > 0 with 2 gamma0 shared with mu = 0"),
                    how, keys, method);
  return make_row(kLargeQuantity, paper, list, all_of(parts, names), how, keys, method);
}

}  // namespace

std::vector<ClaimRow> claim1_rows(const ReportData& d) {
  const std::string qa = "[1] G(mu>0)/G(mu=0), linear regime (smallest gamma0)";
  const std::string qb = "[1] spread of G over mu > 0, linear regime";
  const double band = threshold("ratio_band");
  const std::string how0 = d.sources.linear_regime + " at phi = " +
                           (d.linear_regime_phi ? fmt(*d.linear_regime_phi) : std::string("any")) +
                           ": G of the last cycle, mean over samples per (mu, gamma0); error: "
                           "standard error over samples, or the change over the last cycle";
  const std::string method = differs(d.methods, kSize | kOmega);
  const std::vector<Shear> sh = at_phi(d.linear_regime, d.linear_regime_phi);
  if (sh.empty())
    return {absent_row(qa, "> 1 for every mu > 0", d.sources.linear_regime, how0),
            absent_row(qb, "nearly independent of mu", d.sources.linear_regime, how0),
            absent_row(kLargeQuantity, kLargePaper, d.sources.linear_regime, how0)};
  const Grid grid = grid_of(sh);
  const auto keys = keys_of(sh);
  if (!grid.count(0.0) || grid.size() < 2) {
    const Verdict v = !grid.count(0.0) ? not_tested("no mu = 0 shears")
                                        : not_resolved("no mu > 0 shears");
    return {make_row(qa, "> 1 for every mu > 0", "—", v, how0, keys, method),
            make_row(qb, "nearly independent of mu", "—", v, how0, keys, method),
            make_row(kLargeQuantity, kLargePaper, "—", v, how0, keys, method)};
  }
  const auto& fl = grid.at(0.0);
  const double g_small = fl.begin()->first;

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
    rows.push_back(make_row(qb, "nearly independent of mu (spread < " + fmt(band) + ", our band)", "—",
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
    rows.push_back(make_row(qb, "nearly independent of mu (spread < " + fmt(band) + ", our band)",
                            "(max - min)/mean = " + fmt_pm(spread) + " over " +
                                std::to_string(g_lin_regime.size()) + " mu",
                            judge(spread, band_below(band)),
                            how0 + "; at gamma0 = " + fmt(g_small) +
                                "; rule: the spread's 2σ interval below ratio_band",
                            keys, method));
  }

  rows.push_back(large_amplitude_row(grid, d.methods, how0, keys, method));
  return rows;
}

}  // namespace fj::report
