// Claim 2 (SPEC §6): the linear range narrows as mu falls; mu = 1e-5, 1e-4 show a second plateau
// at the frictionless value; the stress-strain curve at small mu is a loop of two linear
// branches, the second with the frictionless slope. Data: the linear_regime shears (G
// per (mu, gamma0)), the scaling fit (its second-plateau exclusions), the loops.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "analysis/LineFit.h"
#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

// The slope of a branch of the loading half of a loop (strain rising to its maximum) over
// strain in [lo, hi] times the maximum strain, with its error; NaN with too few points.
Estimate branch_slope(const Shear& s, double lo, double hi) {
  if (s.loop_strain.empty()) return {};
  const auto top = std::max_element(s.loop_strain.begin(), s.loop_strain.end());
  const double gmax = *top;
  std::vector<double> x, y;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(top - s.loop_strain.begin()); ++k)
    if (s.loop_strain[k] >= lo * gmax && s.loop_strain[k] <= hi * gmax) {
      x.push_back(s.loop_strain[k]);
      y.push_back(s.loop_stress[k]);
    }
  if (x.size() < static_cast<std::size_t>(threshold("min_loop_points"))) return {};
  const analysis::LineFit l = analysis::fit_line(x, y);
  return {l.slope, l.slope_error, static_cast<double>(l.dof)};
}

// One mu's second plateau: a run of >= plateau_run consecutive gamma0 (not the first) whose
// G / G(mu = 0) is judged within 1 ± plateau_band while G(mu = 0) is still linear, after a
// first plateau judged above 1 + ratio_band at the smallest gamma0. Deviates when no candidate
// point can lie on the band (every one judged outside it); not resolved otherwise.
Verdict plateau_of(const std::map<double, Estimate>& cells, const std::map<double, Estimate>& fl) {
  const double band = threshold("plateau_band"), above = threshold("ratio_band");
  const double linear = threshold("linear_fraction");
  const auto run_needed = static_cast<std::size_t>(threshold("plateau_run"));
  const double fl_lin = fl.begin()->second.value;
  std::size_t run = 0, best = 0, candidates = 0, outside = 0, k = 0;
  Verdict first = not_resolved("no common smallest gamma0 with mu = 0");
  for (const auto& [gamma0, c] : cells) {
    const auto it = fl.find(gamma0);
    if (it == fl.end()) continue;
    const Estimate r = ratio(c, it->second);
    if (k++ == 0) {
      first = judge(r, band_above(1.0 + above));
      continue;
    }
    if (it->second.value < linear * fl_lin) {  // mu = 0 itself has left its linear range
      run = 0;
      continue;
    }
    ++candidates;
    const Verdict v = judge(r, band_pm(1.0, band));
    outside += v.outcome == Outcome::kDeviates ? 1 : 0;
    run = v.outcome == Outcome::kReproduced ? run + 1 : 0;
    best = std::max(best, run);
  }
  if (first.outcome == Outcome::kDeviates) return deviates("no first plateau above G(mu=0)");
  if (best >= run_needed && first.outcome == Outcome::kReproduced)
    return reproduced(std::to_string(best) + " consecutive gamma0 on G(mu=0)");
  if (candidates >= run_needed && outside == candidates)
    return deviates("every gamma0 where mu = 0 is linear lies off G(mu=0)");
  return not_resolved(std::to_string(best) + " consecutive gamma0 on the plateau of " +
                      std::to_string(candidates) + " candidates");
}

}  // namespace

std::vector<ClaimRow> claim2_rows(const ReportData& d) {
  std::vector<ClaimRow> rows;
  const std::string how1 = d.sources.linear_regime + ": mean G per (mu, gamma0) (errors as claim 1)";
  const std::string method = differs(d.methods, kSize | kOmega);
  const std::vector<Shear> sh = at_phi(d.linear_regime, d.linear_regime_phi);
  const std::string qp = "[2] second plateau at G(mu=0) (Fig 1)";
  const std::string qn = "[2] linear range narrows as mu falls";
  const double small_mu = threshold("small_mu_plateau");
  if (sh.empty()) {
    rows.push_back(absent_row(qp, "at mu = 1e-5 and 1e-4", d.sources.linear_regime, how1));
    rows.push_back(absent_row(qn, "gamma_c grows with mu", d.sources.linear_regime, how1));
  } else {
    const Grid grid = grid_of(sh);
    const auto keys = keys_of(sh);
    if (!grid.count(0.0)) {
      rows.push_back(make_row(qp, "at mu = 1e-5 and 1e-4", "—", not_tested("no mu = 0 shears"),
                              how1, keys, method));
    } else {
      std::vector<Verdict> parts;
      std::vector<std::string> names;
      std::string list;
      for (const auto& [mu, cells] : grid) {
        if (mu == 0.0 || mu > small_mu * (1 + 1e-9)) continue;
        parts.push_back(plateau_of(cells, grid.at(0.0)));
        names.push_back(mu_text(mu));
        list += (list.empty() ? "" : "; ") + mu_text(mu) + ": " + parts.back().text();
      }
      rows.push_back(make_row(
          qp, "at mu = 1e-5 and 1e-4", list.empty() ? "—" : list,
          parts.empty() ? not_resolved("no mu of " + d.sources.linear_regime + " <= " + fmt(small_mu)) : all_of(parts, names),
          how1 + "; rule: >= plateau_run consecutive gamma0 whose G/G(mu=0) 2σ interval lies in "
                 "1 ± plateau_band while G(mu=0) >= linear_fraction of its linear value, after "
                 "G/G(mu=0) above 1 + ratio_band at the smallest gamma0; every mu of " +
              d.sources.linear_regime + " <= small_mu_plateau",
          keys, method));
    }
    // gamma_c(mu): the first gamma0 with G below linear_fraction of G at the smallest gamma0.
    std::vector<std::pair<double, double>> gc;
    std::string list;
    const double linear = threshold("linear_fraction");
    for (const auto& [mu, cells] : grid) {
      if (mu == 0.0 || cells.size() < 2) continue;
      const double g_first = cells.begin()->second.value;
      double c = INFINITY;
      for (const auto& [gamma0, cell] : cells)
        if (cell.value < linear * g_first) {
          c = gamma0;
          break;
        }
      gc.emplace_back(mu, c);
      list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + (std::isinf(c) ? "> max" : fmt(c));
    }
    // On a grid of amplitudes: rising somewhere and falling nowhere reproduces; falling
    // anywhere deviates; equal everywhere cannot tell (the grid is too coarse).
    Verdict v;
    bool rises = false, falls = false;
    for (std::size_t k = 1; k < gc.size(); ++k) {
      rises = rises || gc[k].second > gc[k - 1].second;
      falls = falls || gc[k].second < gc[k - 1].second;
    }
    if (gc.size() < 2) v = not_resolved("fewer than 2 mu > 0 with 2 amplitudes");
    else if (falls) v = deviates("gamma_c falls somewhere as mu grows");
    else if (rises) v = reproduced("gamma_c rises with mu and falls nowhere");
    else v = not_resolved("gamma_c equal at every mu: the gamma0 grid cannot tell");
    rows.push_back(make_row(qn, "gamma_c grows with mu", list.empty() ? "—" : list, v,
                            how1 + "; gamma_c = first gamma0 with G < linear_fraction of "
                                   "G(smallest gamma0); rule: rises with mu, never falls",
                            keys, method));
  }

  // Fit 4's exclusions: where the second-plateau rule removed points (what the fit did).
  const std::string qx = "[2] second-plateau points excluded from the scaling fit";
  if (!d.scaling) {
    rows.push_back(absent_row(qx, "the second plateau is excluded", d.sources.scaling,
                              "fit_scaling points table"));
  } else {
    std::map<double, int> excluded;
    std::set<double> mus;
    bool reference = false;
    for (std::size_t k = 0; k < d.scaling->point_mu.size(); ++k) {
      mus.insert(d.scaling->point_mu[k]);
      if (d.scaling->point_reason[k] == 1.0) ++excluded[d.scaling->point_mu[k]];
      if (k < d.scaling->point_g_frictionless.size() &&
          std::isfinite(d.scaling->point_g_frictionless[k]))
        reference = true;
    }
    std::string list;
    for (const auto& [mu, n] : excluded)
      list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + std::to_string(n);
    Verdict v;
    if (!reference) v = not_resolved("no mu = 0 reference among the fit's shears");
    else if (excluded.empty()) v = no_paper_value("none excluded (what the fit did)");
    else if (mus.size() > 1 && excluded.rbegin()->first >= *mus.rbegin())
      v = deviates("points excluded at the largest mu");
    else v = reproduced("only at the smaller mu");
    rows.push_back(make_row(qx, "the second plateau (small mu) is excluded",
                            excluded.empty() ? "none" : list, v,
                            "fit_scaling points table, reason 1 (G within fit.plateau_rtol of "
                            "G(mu=0)); rule: exclusions only below the largest mu of the fit",
                            {d.scaling->key}, method));
  }

  // Fig 2: the second linear branch of the loop has the frictionless slope.
  const std::string ql = "[2] Fig 2 loop: slope of the second branch / frictionless slope";
  const double first_hi = threshold("loop_first_branch"), second_lo = threshold("loop_second_branch");
  const std::string howl =
      d.sources.loops + " observables/loop, loading half: first branch = least squares over gamma <= " +
      fmt(first_hi) + " gamma_max, second over [" + fmt(second_lo) + ", 1] gamma_max, mu = 0 over [" +
      fmt(second_lo) + ", 1]; rule: second/frictionless within 1 ± ratio_band and "
      "first/frictionless above 1 + ratio_band, both by their 2σ intervals";
  if (d.loops.empty()) {
    rows.push_back(absent_row(ql, "1 (and the first branch steeper)", d.sources.loops, howl));
    return rows;
  }
  const Shear* fl = nullptr;
  const Shear* smallest = nullptr;
  for (const auto& s : d.loops) {
    if (s.mu == 0.0) fl = &s;
    else if (!smallest || s.mu < smallest->mu) smallest = &s;
  }
  const double small_loop = threshold("small_mu_loop");
  if (!fl || !smallest) {
    rows.push_back(make_row(ql, "1 (and the first branch steeper)", "—",
                            !fl ? not_tested("no mu = 0 loop") : not_resolved("no mu > 0 loop"), howl,
                            keys_of(d.loops), method));
  } else if (smallest->mu > small_loop * (1 + 1e-9)) {
    // The paper shows the two-branch loop at mu = 1e-6; a larger mu is not expected to slip
    // at gamma0 = 1e-6.
    rows.push_back(make_row(ql, "1 (and the first branch steeper), at mu <= " + fmt(small_loop), "—",
                            not_tested("smallest mu of " + d.sources.loops + " = " +
                                         fmt(smallest->mu) + " > " + fmt(small_loop)),
                            howl, keys_of(d.loops), method));
  } else {
    const Estimate s_fl = branch_slope(*fl, second_lo, 1.0);
    const Estimate slope1 = branch_slope(*smallest, 0.0, first_hi);
    const Estimate slope2 = branch_slope(*smallest, second_lo, 1.0);
    const double band = threshold("ratio_band");
    const Estimate second = ratio(slope2, s_fl), first = ratio(slope1, s_fl);
    const Verdict v = all_of({judge(second, band_pm(1.0, band)), judge(first, band_above(1.0 + band))},
                             {"second branch", "first branch"});
    rows.push_back(make_row(ql + " (" + mu_text(smallest->mu) + ")", "1 (and the first branch steeper)",
                            "second/fl = " + fmt_pm(second) + ", first/fl = " + fmt_pm(first), v,
                            howl, {smallest->key, fl->key}, method));
  }
  return rows;
}

}  // namespace fj::report
