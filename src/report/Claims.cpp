#include "report/Claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "report/Stats.h"

namespace fj::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kNotRun = "not run in this preset";

bool near(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)}); }

template <class T>
std::vector<std::string> keys_of(const std::vector<T>& rows) {
  std::vector<std::string> k;
  for (const auto& r : rows) k.push_back(r.key);
  return k;
}

ClaimRow row(std::string quantity, std::string paper, std::string ours, Verdict v, std::string how,
             std::vector<std::string> keys) {
  return {std::move(quantity), std::move(paper), std::move(ours), std::move(v), std::move(how),
          std::move(keys)};
}

ClaimRow absent(std::string quantity, std::string paper, const std::string& group,
                std::string how) {
  return row(std::move(quantity), std::move(paper), "—", not_resolved(kNotRun + ": no " + group),
             std::move(how), {});
}

// Mean G (and its standard error over samples) per (mu, gamma0) of shears.
struct Cell {
  double g = kNaN, se = kNaN;
  std::size_t n = 0;
};
using Grid = std::map<double, std::map<double, Cell>>;  // mu -> gamma0 -> cell

Grid grid_of(const std::vector<Shear>& shears) {
  std::map<double, std::map<double, std::vector<double>>> raw;
  for (const auto& s : shears) {
    auto& by_gamma = raw[s.mu];
    double g0 = s.gamma0;
    for (const auto& [known, v] : by_gamma)
      if (near(known, s.gamma0)) g0 = known;
    by_gamma[g0].push_back(s.g);
  }
  Grid grid;
  for (const auto& [mu, by_gamma] : raw)
    for (const auto& [gamma0, gs] : by_gamma) grid[mu][gamma0] = {mean(gs), standard_error(gs), gs.size()};
  return grid;
}

// The ratio a/b with the error from both standard errors (0 where one sample each).
std::pair<double, double> ratio(const Cell& a, const Cell& b) {
  const double r = a.g / b.g;
  const double ea = std::isfinite(a.se) ? a.se / a.g : 0.0;
  const double eb = std::isfinite(b.se) ? b.se / b.g : 0.0;
  return {r, std::fabs(r) * std::sqrt(ea * ea + eb * eb)};
}

std::string mu_text(double mu) { return "mu = " + fmt(mu); }

// The shears at one phi (all of them when the manifest gives no phi).
std::vector<Shear> at_phi(const std::vector<Shear>& shears, const std::optional<double>& phi) {
  if (!phi) return shears;
  std::vector<Shear> out;
  for (const auto& s : shears)
    if (std::fabs(s.phi - *phi) <= 1e-9) out.push_back(s);
  return out;
}

// phi_c of a shear's sample: its own find_phic, else the mean at its mu.
double phi_c_for(const Shear& s, const std::vector<Phic>& phic) {
  std::vector<double> same_mu;
  for (const auto& f : phic) {
    if (f.sample == s.sample) return f.phi_c;
    if (near(f.mu, s.mu)) same_mu.push_back(f.phi_c);
  }
  return mean(same_mu);
}

}  // namespace

// ---- claim 4: b1, b2, c, A0 -------------------------------------------------------------

std::vector<ClaimRow> scaling_rows(const ReportData& d) {
  struct Par {
    const char* name;
    double paper, paper_error;
  };
  const Par pars[] = {{"b1", 1.00, 0.02}, {"b2", 0.90, 0.02}, {"c = A1", 1.13, 0.02}, {"A0", -1.13, 0.22}};
  const std::string how =
      "fit_scaling (Levenberg-Marquardt of G/G_lin = 1/(1 + exp(A0 + A1 ln x)), second plateau "
      "excluded); rule: value within 2 sigma_combined";
  std::vector<ClaimRow> rows;
  for (const Par& p : pars) {
    const std::string q = std::string("[4] scaling exponent ") + p.name;
    const std::string paper = fmt_pm(p.paper, p.paper_error);
    if (!d.scaling) {
      rows.push_back(absent(q, paper, "fig4.scaling", how));
      continue;
    }
    const Scaling& s = *d.scaling;
    const std::string n = std::string(p.name);
    const double v = n == "b1" ? s.b1 : n == "b2" ? s.b2 : n == "A0" ? s.a0 : s.c;
    const double e = n == "b1" ? s.b1_error : n == "b2" ? s.b2_error : n == "A0" ? s.a0_error : s.c_error;
    Verdict verdict = s.converged ? judge_value(v, e, p.paper, p.paper_error)
                                  : not_resolved("fit not converged");
    if (s.converged && s.used < 10)
      verdict = not_resolved("only " + fmt(s.used) + " points in the fit (< 10)");
    rows.push_back(row(q, paper, fmt_pm(v, e), verdict,
                       how + "; " + fmt(s.used) + " of " + fmt(s.points) + " points used, reduced chi2 " +
                           fmt(s.reduced_chi2),
                       {s.key}));
  }
  return rows;
}

// ---- a, claim 7 -----------------------------------------------------------------------------

std::vector<ClaimRow> exponent_rows(const ReportData& d) {
  const std::string how =
      "fit_g0_dz per_mu: a of each mu whose fit G_lin = G0 + A dphi^a converged, combined as the "
      "inverse-variance weighted mean (error scaled up by sqrt(chi2/dof) when the a scatter more "
      "than their errors)";
  std::vector<ClaimRow> rows;
  const std::string q1 = "[7] exponent a of G_lin - G0 ~ dphi^a", q2 = "[7] a ~ 1/2";
  if (!d.g0) {
    rows.push_back(absent(q1, "0.52 ± 0.01", "fig5.g0", how));
    rows.push_back(absent(q2, "~0.5", "fig5.g0", how));
    return rows;
  }
  double sw = 0.0, swa = 0.0;
  std::vector<double> as;
  std::string list;
  for (const auto& r : d.g0->per_mu)
    if (r.converged && std::isfinite(r.a) && r.a_error > 0.0) {
      const double w = 1.0 / (r.a_error * r.a_error);
      sw += w;
      swa += w * r.a;
      as.push_back(r.a);
      list += (list.empty() ? "" : ", ") + mu_text(r.mu) + ": " + fmt_pm(r.a, r.a_error);
    }
  if (as.empty()) {
    const Verdict v = not_resolved("no converged G0 fit");
    rows.push_back(row(q1, "0.52 ± 0.01", "—", v, how, {d.g0->key}));
    rows.push_back(row(q2, "~0.5", "—", v, how, {d.g0->key}));
    return rows;
  }
  const double a = swa / sw;
  double chi2 = 0.0;
  for (const auto& r : d.g0->per_mu)
    if (r.converged && std::isfinite(r.a) && r.a_error > 0.0)
      chi2 += (r.a - a) * (r.a - a) / (r.a_error * r.a_error);
  double err = 1.0 / std::sqrt(sw);
  if (as.size() > 1) err *= std::max(1.0, std::sqrt(chi2 / static_cast<double>(as.size() - 1)));
  const std::string ours = fmt_pm(a, err) + " (" + list + ")";
  rows.push_back(row(q1, "0.52 ± 0.01 (main text; the supplement says ± 0.1)", ours,
                     judge_value(a, err, 0.52, 0.01), how + "; rule: within 2 sigma_combined",
                     {d.g0->key}));
  rows.push_back(row(q2, "~0.5 (read as 0.5 ± 0.1)", fmt_pm(a, err),
                     judge_value(a, err, 0.5, kExponentReading),
                     how + "; rule: within 2 sigma_combined of 0.5 ± 0.1", {d.g0->key}));
  return rows;
}

// ---- phi_c(mu), Z0(mu) ------------------------------------------------------------------------

std::vector<ClaimRow> phic_rows(const ReportData& d) {
  const std::vector<Phic>& src = d.s5.empty() ? d.fig3_phic : d.s5;
  const std::string group = d.s5.empty() ? "fig3.phic" : "S5.phic";
  std::vector<ClaimRow> rows;
  if (src.empty()) {
    rows.push_back(absent("[5] phi_c(mu)", "~0.84 at mu = 0.01; falls with mu (Fig S5)", "S5.phic",
                          "find_phic"));
    rows.push_back(absent("[5] Z0(mu)", "falls from ~4 with mu (Fig S7)", "S5.phic", "find_phic"));
    return rows;
  }
  std::map<double, std::vector<const Phic*>> by_mu;
  for (const auto& f : src) by_mu[f.mu].push_back(&f);
  for (const auto& [mu, fs] : by_mu) {
    std::vector<double> pc, z;
    std::vector<std::string> keys;
    for (const Phic* f : fs) {
      pc.push_back(f->phi_c);
      z.push_back(f->z0);
      keys.push_back(f->key);
    }
    const double se_pc = fs.size() > 1 ? standard_error(pc) : kNaN;
    const double se_z = fs.size() > 1 ? standard_error(z) : kNaN;
    const std::string how = group + ": mean over " + std::to_string(fs.size()) +
                            " sample(s) of find_phic's phi_c and Z0 (rattlers removed); error = "
                            "standard error of the mean over samples";
    const std::string n = " (" + std::to_string(fs.size()) + (fs.size() == 1 ? " sample)" : " samples)");
    if (near(mu, 0.01)) {
      Verdict v = judge_value(mean(pc), se_pc, 0.84, kPhicReading);
      rows.push_back(row("[3,5] phi_c(" + mu_text(mu) + ")", "~0.84 (read as 0.84 ± 0.005)",
                         fmt_pm(mean(pc), se_pc) + n, v, how + "; rule: within 2 sigma_combined",
                         keys));
    } else {
      rows.push_back(row("[5] phi_c(" + mu_text(mu) + ")", "not quoted (Fig S5 only)",
                         fmt_pm(mean(pc), se_pc) + n, no_paper_value("trend: see claim 5"), how,
                         keys));
    }
    const bool frictionless = mu == 0.0;
    rows.push_back(row("[5] Z0(" + mu_text(mu) + ")",
                       frictionless ? "4 (isostatic, frictionless)" : "not quoted (Fig S7 only)",
                       fmt_pm(mean(z), se_z) + n,
                       frictionless ? judge_value(mean(z), se_z, 4.0, kZ0Reading)
                                    : no_paper_value("trend: see claim 5"),
                       how + (frictionless ? "; rule: within 2 sigma_combined of 4 ± 0.2" : ""),
                       keys));
  }
  return rows;
}

// ---- claim 1 ----------------------------------------------------------------------------------

std::vector<ClaimRow> claim1_rows(const ReportData& d) {
  const std::string qa = "[1] G(mu>0)/G(mu=0), linear regime (smallest gamma0)";
  const std::string qb = "[1] spread of G over mu > 0, linear regime";
  const std::string qc = "[1] G(mu>0)/G(mu=0) at the largest gamma0";
  const std::string how0 = "fig1.shear at phi = " + (d.fig1_phi ? fmt(*d.fig1_phi) : std::string("any")) +
                           ": G of the last cycle, mean over samples per (mu, gamma0)";
  const std::vector<Shear> sh = at_phi(d.fig1, d.fig1_phi);
  if (sh.empty())
    return {absent(qa, "> 1 for every mu > 0", "fig1.shear", how0),
            absent(qb, "nearly independent of mu", "fig1.shear", how0),
            absent(qc, "~1", "fig1.shear", how0)};
  const Grid grid = grid_of(sh);
  const auto keys = keys_of(sh);
  std::vector<ClaimRow> rows;
  if (!grid.count(0.0) || grid.size() < 2) {
    const Verdict v = not_resolved(!grid.count(0.0) ? "no mu = 0 shears" : "no mu > 0 shears");
    return {row(qa, "> 1 for every mu > 0", "—", v, how0, keys),
            row(qb, "nearly independent of mu", "—", v, how0, keys), row(qc, "~1", "—", v, how0, keys)};
  }
  const auto& fl = grid.at(0.0);
  const double g_small = fl.begin()->first, g_large = fl.rbegin()->first;

  // (a) every mu > 0 above mu = 0 at the smallest gamma0, by 2 sigma where samples give one.
  std::string list;
  Verdict va = reproduced();
  std::vector<double> g_lin_regime;
  for (const auto& [mu, cells] : grid) {
    if (mu == 0.0 || !cells.count(g_small)) continue;
    const auto [r, e] = ratio(cells.at(g_small), fl.at(g_small));
    g_lin_regime.push_back(cells.at(g_small).g);
    list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + fmt_pm(r, e);
    if (!(r > 1.0)) {
      va = deviates("ratio " + fmt(r) + " <= 1 at " + mu_text(mu));
    } else if (e > 0.0 && r - 1.0 < 2.0 * e && va.outcome == Outcome::kReproduced) {
      va = not_resolved("ratio " + fmt(r) + " within 2 sigma of 1 at " + mu_text(mu));
    }
  }
  if (g_lin_regime.empty()) va = not_resolved("no mu > 0 shear at gamma0 = " + fmt(g_small));
  rows.push_back(row(qa + " = " + fmt(g_small), "> 1 for every mu > 0", list.empty() ? "—" : list, va,
                     how0 + "; rule: every ratio > 1, by 2 sigma where the samples give an error",
                     keys));

  // (b) relative spread (max - min)/mean over mu > 0.
  if (g_lin_regime.size() < 2) {
    rows.push_back(row(qb, "nearly independent of mu", "—", not_resolved("fewer than 2 mu > 0"), how0, keys));
  } else {
    const auto [lo, hi] = std::minmax_element(g_lin_regime.begin(), g_lin_regime.end());
    const double rel = (*hi - *lo) / mean(g_lin_regime);
    rows.push_back(row(qb, "nearly independent of mu",
                       "(max - min)/mean = " + fmt(rel) + " over " +
                           std::to_string(g_lin_regime.size()) + " mu",
                       judge_bound(rel, kRelativeTolerance, "spread"),
                       how0 + "; at gamma0 = " + fmt(g_small) + "; rule: spread <= 10%", keys));
  }

  // (c) the ratio at the largest gamma0 ~ 1.
  list.clear();
  double worst = 0.0;
  std::size_t n = 0;
  for (const auto& [mu, cells] : grid) {
    if (mu == 0.0 || !cells.count(g_large)) continue;
    const auto [r, e] = ratio(cells.at(g_large), fl.at(g_large));
    list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + fmt_pm(r, e);
    worst = std::max(worst, std::fabs(r - 1.0));
    ++n;
  }
  rows.push_back(row(qc + " = " + fmt(g_large), "~1 (G(mu>0) ~ G(mu=0))", n ? list : "—",
                     n ? judge_bound(worst, kRelativeTolerance, "largest |ratio - 1|")
                       : not_resolved("no mu > 0 shear at gamma0 = " + fmt(g_large)),
                     how0 + "; rule: every |ratio - 1| <= 10%", keys));
  return rows;
}

// ---- claim 2 ----------------------------------------------------------------------------------

namespace {

// The slope of a branch of the loading half of a loop (strain rising to its maximum) over
// strain in [lo, hi] times the maximum strain; NaN with fewer than 5 points.
double branch_slope(const Shear& s, double lo, double hi) {
  if (s.loop_strain.empty()) return kNaN;
  const auto top = std::max_element(s.loop_strain.begin(), s.loop_strain.end());
  const double gmax = *top;
  std::vector<double> x, y;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(top - s.loop_strain.begin()); ++k)
    if (s.loop_strain[k] >= lo * gmax && s.loop_strain[k] <= hi * gmax) {
      x.push_back(s.loop_strain[k]);
      y.push_back(s.loop_stress[k]);
    }
  return x.size() >= 5 ? fit_line(x, y).slope : kNaN;
}

}  // namespace

std::vector<ClaimRow> claim2_rows(const ReportData& d) {
  std::vector<ClaimRow> rows;
  const std::string how1 = "fig1.shear: mean G per (mu, gamma0)";
  const std::vector<Shear> sh = at_phi(d.fig1, d.fig1_phi);
  const std::string qp = "[2] second plateau at G(mu=0) (Fig 1)";
  const std::string qn = "[2] linear range narrows as mu falls";
  if (sh.empty()) {
    rows.push_back(absent(qp, "at mu = 1e-5 and 1e-4", "fig1.shear", how1));
    rows.push_back(absent(qn, "gamma_c grows with mu", "fig1.shear", how1));
  } else {
    const Grid grid = grid_of(sh);
    const auto keys = keys_of(sh);
    if (!grid.count(0.0)) {
      rows.push_back(row(qp, "at mu = 1e-5 and 1e-4", "—", not_resolved("no mu = 0 shears"), how1, keys));
    } else {
      const auto& fl = grid.at(0.0);
      const double fl_lin = fl.begin()->second.g;
      std::string found, missing;
      std::size_t small = 0, small_found = 0;
      for (const auto& [mu, cells] : grid) {
        if (mu == 0.0) continue;
        // A plateau: >= 2 consecutive gamma0 (not the first) with G within 5% of G(mu = 0),
        // where mu = 0 is still linear (>= 90% of its smallest-gamma0 G), after a first plateau
        // above it (G > 1.1 G(mu = 0) at the smallest gamma0).
        std::size_t run = 0, best = 0, k = 0;
        bool first_above = false;
        for (const auto& [gamma0, c] : cells) {
          const auto it = fl.find(gamma0);
          if (it == fl.end()) continue;
          const double r = c.g / it->second.g;
          if (k++ == 0) {
            first_above = r > 1.0 + kRelativeTolerance;
            continue;
          }
          const bool on = std::fabs(r - 1.0) <= kPlateauTolerance &&
                          it->second.g >= (1.0 - kRelativeTolerance) * fl_lin;
          run = on ? run + 1 : 0;
          best = std::max(best, run);
        }
        const bool plateau = first_above && best >= 2;
        if (plateau) found += (found.empty() ? "" : ", ") + fmt(mu);
        if (mu <= 1e-4 * (1 + 1e-9)) {
          ++small;
          if (plateau) ++small_found;
          else missing += (missing.empty() ? "" : ", ") + fmt(mu);
        }
      }
      Verdict v = small == 0 ? not_resolved("no mu <= 1e-4 in fig1")
                  : small_found == small ? reproduced()
                                         : deviates("none at mu = " + missing);
      rows.push_back(row(qp, "at mu = 1e-5 and 1e-4", found.empty() ? "none" : "at mu = " + found, v,
                         how1 + "; rule: >= 2 consecutive gamma0 with |G/G(mu=0) - 1| <= 5% while "
                                "G(mu=0) >= 90% of its linear value, after G > 1.1 G(mu=0) at the "
                                "smallest gamma0; reproduced when every fig1 mu <= 1e-4 has one",
                         keys));
    }
    // gamma_c(mu): the first gamma0 where G < 90% of G at the smallest gamma0 (inf if none).
    std::vector<std::pair<double, double>> gc;
    std::string list;
    for (const auto& [mu, cells] : grid) {
      if (mu == 0.0 || cells.size() < 2) continue;
      const double g_first = cells.begin()->second.g;
      double c = INFINITY;
      for (const auto& [gamma0, cell] : cells)
        if (cell.g < (1.0 - kRelativeTolerance) * g_first) {
          c = gamma0;
          break;
        }
      gc.emplace_back(mu, c);
      list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + (std::isinf(c) ? "> max" : fmt(c));
    }
    Verdict v;
    const bool any_finite = std::any_of(gc.begin(), gc.end(), [](auto& p) { return std::isfinite(p.second); });
    if (gc.size() < 2 || !any_finite) {
      v = not_resolved(gc.size() < 2 ? "fewer than 2 mu > 0 with 2 amplitudes" : "no mu leaves its linear range");
    } else {
      v = reproduced();
      for (std::size_t k = 1; k < gc.size(); ++k)
        if (gc[k].second < gc[k - 1].second)
          v = deviates("gamma_c(" + fmt(gc[k].first) + ") < gamma_c(" + fmt(gc[k - 1].first) + ")");
    }
    rows.push_back(row(qn, "gamma_c grows with mu", list.empty() ? "—" : list, v,
                       how1 + "; gamma_c = first gamma0 with G < 90% of G(smallest gamma0); rule: "
                              "gamma_c non-decreasing in mu",
                       keys_of(sh)));
  }

  // Fit 4's exclusions: where the second-plateau rule removed points.
  const std::string qx = "[2] second-plateau points excluded from the scaling fit";
  if (!d.scaling) {
    rows.push_back(absent(qx, "the second plateau is excluded", "fig4.scaling", "fit_scaling points table"));
  } else {
    std::map<double, int> excluded;
    std::set<double> mus;
    bool reference = false;
    for (std::size_t k = 0; k < d.scaling->point_mu.size(); ++k) {
      mus.insert(d.scaling->point_mu[k]);
      if (d.scaling->point_reason[k] == 1.0) ++excluded[d.scaling->point_mu[k]];
      if (k < d.scaling->point_g_frictionless.size() && std::isfinite(d.scaling->point_g_frictionless[k]))
        reference = true;
    }
    std::string list;
    for (const auto& [mu, n] : excluded) list += (list.empty() ? "" : ", ") + mu_text(mu) + ": " + std::to_string(n);
    Verdict v;
    if (!reference) v = not_resolved("no mu = 0 reference among the fit's shears");
    else if (excluded.empty()) v = no_paper_value("none excluded");
    else if (mus.size() > 1 && excluded.rbegin()->first >= *mus.rbegin()) v = deviates("points excluded at the largest mu");
    else v = reproduced("only at the smaller mu");
    rows.push_back(row(qx, "the second plateau (small mu) is excluded", excluded.empty() ? "none" : list, v,
                       "fit_scaling points table, reason 1 (G within fit.plateau_rtol of G(mu=0)); "
                       "rule: exclusions only below the largest mu of the fit",
                       {d.scaling->key}));
  }

  // Fig 2: the second linear branch of the loop has the frictionless slope.
  const std::string ql = "[2] Fig 2 loop: slope of the second branch / frictionless slope";
  const std::string howl = "fig2.shear observables/loop, loading half: first branch = OLS over "
                           "gamma <= 0.2 gamma_max, second = over [0.6, 1] gamma_max; mu = 0 over "
                           "[0.6, 1]; rule: second/frictionless within 10% and first/frictionless > 1.1";
  if (d.fig2.empty()) {
    rows.push_back(absent(ql, "1 (and the first branch steeper)", "fig2.shear", howl));
  } else {
    const Shear* fl = nullptr;
    const Shear* smallest = nullptr;
    for (const auto& s : d.fig2) {
      if (s.mu == 0.0) fl = &s;
      else if (!smallest || s.mu < smallest->mu) smallest = &s;
    }
    if (fl && smallest && smallest->mu > 1e-5 * (1 + 1e-9)) {
      // The paper shows the two-branch loop at mu = 1e-6 (and the second plateau at 1e-5,
      // 1e-4); a larger mu is not expected to slip at gamma0 = 1e-6.
      rows.push_back(row(ql, "1 (and the first branch steeper), at mu <= 1e-5", "—",
                         not_resolved("smallest fig2 mu = " + fmt(smallest->mu) + " > 1e-5"), howl,
                         keys_of(d.fig2)));
    } else if (!fl || !smallest) {
      rows.push_back(row(ql, "1 (and the first branch steeper)", "—",
                         not_resolved(!fl ? "no mu = 0 loop" : "no mu > 0 loop"), howl, keys_of(d.fig2)));
    } else {
      const double s_fl = branch_slope(*fl, 0.6, 1.0);
      const double s1 = branch_slope(*smallest, 0.0, 0.2), s2 = branch_slope(*smallest, 0.6, 1.0);
      Verdict v;
      if (!std::isfinite(s_fl) || !std::isfinite(s1) || !std::isfinite(s2) || s_fl == 0.0) {
        v = not_resolved("too few loop points (< 5 per branch)");
      } else {
        v = judge_bound(std::fabs(s2 / s_fl - 1.0), kRelativeTolerance, "|second/frictionless - 1|");
        if (v.outcome == Outcome::kReproduced && !(s1 / s_fl > 1.0 + kRelativeTolerance))
          v = deviates("first branch not steeper: first/frictionless = " + fmt(s1 / s_fl));
      }
      rows.push_back(row(ql + " (" + mu_text(smallest->mu) + ")", "1 (and the first branch steeper)",
                         "second/fl = " + fmt(s2 / s_fl) + ", first/fl = " + fmt(s1 / s_fl), v, howl,
                         {smallest->key, fl->key}));
    }
  }
  return rows;
}

// ---- claim 3 ----------------------------------------------------------------------------------

std::vector<ClaimRow> claim3_rows(const ReportData& d) {
  const std::string qa = "[3] jump of G at phi_c, smallest gamma0";
  const std::string qb = "[3] the jump shrinks at larger gamma0";
  const std::string qc = "[3] exponent of G ~ (phi - phi_c) at the largest gamma0";
  const std::string how =
      "fig3.shear with fig3.phic (each sample's own phi_c, else the mean at its mu): jump J = "
      "(G(first phi >= phi_c) - G(last phi < phi_c, 0 if none)) / G(largest phi), mean over samples";
  std::vector<Shear> sh;
  for (const auto& s : d.fig3)
    if (!d.fig3_mu || near(s.mu, *d.fig3_mu)) sh.push_back(s);
  if (sh.empty() || d.fig3_phic.empty()) {
    const std::string g = sh.empty() ? "fig3.shear" : "fig3.phic";
    return {absent(qa, "discontinuous at phi_c ~ 0.84 (gamma0 = 1e-6)", g, how),
            absent(qb, "J(largest gamma0) < J(smallest)", g, how), absent(qc, "~1", g, how)};
  }
  std::vector<std::string> keys = keys_of(sh);
  for (const auto& f : d.fig3_phic) keys.push_back(f.key);
  // sample -> gamma0 -> (phi, G) sorted by phi
  std::map<double, std::map<std::string, std::vector<std::pair<double, double>>>> by_gamma;
  std::map<std::string, double> phic_of;
  for (const auto& s : sh) {
    double g0 = s.gamma0;
    for (const auto& [known, v] : by_gamma)
      if (near(known, s.gamma0)) g0 = known;
    by_gamma[g0][s.sample].emplace_back(s.phi, s.g);
    phic_of[s.sample] = phi_c_for(s, d.fig3_phic);
  }
  std::map<double, double> jump;  // gamma0 -> mean J
  for (auto& [gamma0, samples] : by_gamma) {
    std::vector<double> js;
    for (auto& [sample, pts] : samples) {
      std::sort(pts.begin(), pts.end());
      const double pc = phic_of[sample];
      if (!std::isfinite(pc)) continue;
      double below = 0.0, above = kNaN;
      for (const auto& [phi, g] : pts) {
        if (phi < pc - 1e-9) below = g;
        else if (std::isnan(above)) above = g;
      }
      if (std::isnan(above) || pts.back().first < pc - 1e-9 || pts.size() < 2) continue;
      js.push_back((above - below) / pts.back().second);
    }
    if (!js.empty()) jump[gamma0] = mean(js);
  }
  std::vector<ClaimRow> rows;
  if (jump.empty()) {
    const Verdict v = not_resolved("fewer than 2 states at or above phi_c per sample");
    return {row(qa, "discontinuous", "—", v, how, keys), row(qb, "shrinks", "—", v, how, keys),
            row(qc, "~1", "—", v, how, keys)};
  }
  const auto& [g_small, j_small] = *jump.begin();
  rows.push_back(row(qa + " = " + fmt(g_small), "discontinuous (a finite step)",
                     "J = " + fmt(j_small),
                     j_small >= kJumpFraction ? reproduced("J >= " + fmt(kJumpFraction))
                                              : deviates("J < " + fmt(kJumpFraction) + ": no step"),
                     how + "; rule: J >= 10% of G at the largest phi", keys));
  if (jump.size() < 2) {
    rows.push_back(row(qb, "J(largest gamma0) < J(smallest)", "—", not_resolved("one gamma0 only"), how, keys));
  } else {
    const auto& [g_large, j_large] = *jump.rbegin();
    rows.push_back(row(qb, "J(largest gamma0) < J(smallest)",
                       "J(" + fmt(g_large) + ") = " + fmt(j_large) + " vs J(" + fmt(g_small) + ") = " + fmt(j_small),
                       j_large < j_small ? reproduced() : deviates("J does not fall"),
                       how + "; rule: J at the largest gamma0 below J at the smallest", keys));
  }
  // The exponent of G against phi - phi_c at the largest gamma0 (phi > phi_c only).
  const auto& largest = by_gamma.rbegin()->second;
  std::vector<double> x, y;
  for (const auto& [sample, pts] : largest)
    for (const auto& [phi, g] : pts)
      if (phi - phic_of[sample] > 1e-9 && g > 0.0) {
        x.push_back(std::log(phi - phic_of[sample]));
        y.push_back(std::log(g));
      }
  const Line l = fit_line(x, y);
  rows.push_back(row(qc + " = " + fmt(by_gamma.rbegin()->first), "~1 (read as 1 ± 0.1)",
                     fmt_pm(l.slope, l.slope_error) + " (" + std::to_string(l.n) + " states)",
                     l.n < 3 ? not_resolved("fewer than 3 states above phi_c")
                             : judge_value(l.slope, l.slope_error, 1.0, kExponentReading),
                     how + "; exponent = OLS slope of ln G vs ln(phi - phi_c); rule: within 2 "
                           "sigma_combined of 1 ± 0.1",
                     keys));
  return rows;
}

// ---- claim 5 ----------------------------------------------------------------------------------

std::vector<ClaimRow> claim5_rows(const ReportData& d) {
  std::vector<ClaimRow> rows;
  const std::string howg = "fit_g0_dz per_mu (G0 of each converged fit G_lin = G0 + A dphi^a)";
  if (!d.g0) {
    rows.push_back(absent("[5] G0(mu) > 0", "> 0 for every mu", "fig5.g0", howg));
    rows.push_back(absent("[5] G0 falls with mu", "falls, largest as mu -> 0", "fig5.g0", howg));
    rows.push_back(absent("[5] G0 ∝ Z0 - 3: slope, R^2", "proportional (Fig S6)", "fig5.g0", howg));
  } else {
    std::vector<double> lmu, g0s;
    std::string list, bad;
    for (const auto& r : d.g0->per_mu)
      if (r.mu > 0.0 && r.converged) {
        lmu.push_back(std::log(r.mu));
        g0s.push_back(r.g0);
        list += (list.empty() ? "" : ", ") + mu_text(r.mu) + ": " + fmt_pm(r.g0, r.g0_error);
        if (!(r.g0 - 2.0 * r.g0_error > 0.0)) bad += (bad.empty() ? "" : ", ") + fmt(r.mu);
      }
    const std::vector<std::string> k = {d.g0->key};
    rows.push_back(row("[5] G0(mu) > 0", "> 0 for every mu", list.empty() ? "—" : list,
                       lmu.empty() ? not_resolved("no converged G0 fit")
                       : bad.empty() ? reproduced()
                                     : deviates("G0 not 2 sigma above 0 at mu = " + bad),
                       howg + "; rule: every G0 > 2 sigma", k));
    const Line l = fit_line(lmu, g0s);
    rows.push_back(row("[5] G0 falls with mu", "falls, largest as mu -> 0",
                       "d G0 / d ln mu = " + fmt_pm(l.slope, l.slope_error) + " over " + std::to_string(l.n) + " mu",
                       judge_trend(l.slope, l.slope_error, l.n, -1),
                       howg + "; OLS of G0 vs ln mu over converged mu > 0; rule: slope < 0 at >= 2 sigma", k));
    const std::string ours = "slope " + fmt_pm(d.g0->slope, d.g0->slope_error) + ", R^2 = " +
                             fmt(d.g0->r_squared) + " (centred " + fmt(d.g0->r_squared_centered) +
                             "), n = " + std::to_string(d.g0->n);
    Verdict v;
    if (d.g0->n < 3 || !std::isfinite(d.g0->slope))
      v = not_resolved("line over " + std::to_string(d.g0->n) + " mu (< 3)");
    else if (!(d.g0->slope > 2.0 * d.g0->slope_error))
      v = deviates("slope not > 0 at 2 sigma");
    else
      v = judge_bound(1.0 - d.g0->r_squared_centered, 0.2, "1 - R^2 (centred)");
    rows.push_back(row("[5] G0 ∝ Z0 - 3: slope, R^2", "proportional (Fig S6; no slope quoted)", ours, v,
                       "fit_g0_dz fit/line: G0 = s (Z0 - 3) through the origin over the mu > 0 "
                       "with converged G0; rule: n >= 3, s > 0 at 2 sigma and centred R^2 >= 0.8",
                       k));
  }
  // Z0 and phi_c trends against ln mu, from the sample means (S5, else fig5's per_mu).
  const std::vector<Phic>& src = d.s5.empty() ? d.fig3_phic : d.s5;
  for (int which = 0; which < 2; ++which) {
    const std::string q = which == 0 ? "[5] Z0 falls with mu" : "[5] phi_c falls with mu";
    std::vector<double> x, y;
    std::vector<std::string> keys;
    for (const auto& f : src)
      if (f.mu > 0.0) {
        x.push_back(std::log(f.mu));
        y.push_back(which == 0 ? f.z0 : f.phi_c);
        keys.push_back(f.key);
      }
    std::set<double> mus;
    for (const auto& f : src) if (f.mu > 0.0) mus.insert(f.mu);
    const std::string how = "S5.phic: OLS of every sample's " + std::string(which == 0 ? "Z0" : "phi_c") +
                            " vs ln mu over mu > 0; rule: slope < 0 at >= 2 sigma, >= 3 values of mu";
    if (src.empty()) {
      rows.push_back(absent(q, "falls", "S5.phic", how));
      continue;
    }
    const Line l = fit_line(x, y);
    Verdict v = mus.size() < 3 ? not_resolved("only " + std::to_string(mus.size()) + " values of mu (< 3)")
                               : judge_trend(l.slope, l.slope_error, l.n, -1);
    rows.push_back(row(q, which == 0 ? "falls from ~4 (Fig S7)" : "falls (Fig S5)",
                       "d/d ln mu = " + fmt_pm(l.slope, l.slope_error) + " over " + std::to_string(mus.size()) + " mu",
                       v, how, keys));
  }
  return rows;
}

// ---- claim 6 ----------------------------------------------------------------------------------

std::vector<ClaimRow> claim6_rows(const ReportData& d) {
  const std::string q1 = "[6] slope of ln G'' vs ln omega";
  const std::string q2 = "[6] spread of G over omega < 1e-2";
  const std::string how = "S1.shear (mu = " + (d.s1_mu ? fmt(*d.s1_mu) : std::string("?")) +
                          ", gamma0 = " + (d.s1_gamma0 ? fmt(*d.s1_gamma0) : std::string("?")) +
                          "), grouped by state (sample, phi)";
  if (d.s1.empty()) return {absent(q1, "1 (G'' ∝ omega)", "S1.shear", how), absent(q2, "G independent of omega", "S1.shear", how)};
  std::map<std::pair<std::string, double>, std::vector<const Shear*>> states;
  for (const auto& s : d.s1) states[{s.sample, s.phi}].push_back(&s);
  // G'': one OLS slope per state with >= 3 omegas, combined by inverse variance.
  double sw = 0.0, sws = 0.0;
  std::string list;
  double worst = -1.0;
  std::string spread_list;
  for (const auto& [state, ss] : states) {
    std::vector<double> x, y, g_low;
    for (const Shear* s : ss) {
      if (s->omega > 0.0 && s->g_loss > 0.0) {
        x.push_back(std::log(s->omega));
        y.push_back(std::log(s->g_loss));
      }
      if (s->omega < 1e-2) g_low.push_back(s->g);
    }
    const Line l = fit_line(x, y);
    if (l.n >= 3 && std::isfinite(l.slope_error)) {
      // An exact power law has a zero error: floor it so that its weight stays finite.
      const double e = std::max(l.slope_error, 1e-12);
      const double w = 1.0 / (e * e);
      sw += w;
      sws += w * l.slope;
      list += (list.empty() ? "" : ", ") + std::string("phi = ") + fmt(state.second) + ": " + fmt_pm(l.slope, l.slope_error);
    }
    if (g_low.size() >= 2) {
      const auto [lo, hi] = std::minmax_element(g_low.begin(), g_low.end());
      const double rel = (*hi - *lo) / std::fabs(mean(g_low));
      worst = std::max(worst, rel);
      spread_list += (spread_list.empty() ? "" : ", ") + std::string("phi = ") + fmt(state.second) + ": " + fmt(rel);
    }
  }
  std::vector<ClaimRow> rows;
  const auto keys = keys_of(d.s1);
  if (sw == 0.0) {
    rows.push_back(row(q1, "1 (read as 1 ± 0.1)", "—", not_resolved("no state with >= 3 omegas"), how, keys));
  } else {
    const double s = sws / sw, e = 1.0 / std::sqrt(sw);
    rows.push_back(row(q1, "1 (read as 1 ± 0.1)", fmt_pm(s, e) + " (" + list + ")",
                       judge_value(s, e, 1.0, kExponentReading),
                       how + "; OLS of ln G'' vs ln omega per state, inverse-variance mean; rule: "
                             "within 2 sigma_combined of 1 ± 0.1",
                       keys));
  }
  rows.push_back(row(q2, "independent of omega",
                     worst < 0.0 ? "—" : "(max - min)/mean: " + spread_list,
                     worst < 0.0 ? not_resolved("no state with >= 2 omegas below 1e-2")
                                 : judge_bound(worst, kRelativeTolerance, "largest spread"),
                     how + "; rule: (max - min)/mean of G over omega < 1e-2 <= 10% in every state", keys));
  return rows;
}

std::vector<ClaimRow> all_claims(const ReportData& d) {
  std::vector<ClaimRow> rows;
  for (auto part : {claim1_rows(d), claim2_rows(d), claim3_rows(d), scaling_rows(d), claim5_rows(d),
                    phic_rows(d), claim6_rows(d), exponent_rows(d)})
    rows.insert(rows.end(), part.begin(), part.end());
  return rows;
}

// ---- the protocol table -----------------------------------------------------------------------

std::vector<ProtocolRow> protocol_rows(const ReportData& d) {
  std::map<std::pair<double, double>, std::vector<const Phic*>> groups;
  for (const auto* v : {&d.s5, &d.trelax})
    for (const auto& f : *v) groups[{f.mu, f.t_relax_min}].push_back(&f);
  std::vector<ProtocolRow> rows;
  for (const auto& [k, fs] : groups) {
    std::vector<double> pc, z;
    ProtocolRow r;
    r.mu = k.first;
    r.t_relax_min = k.second;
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
  std::set<double> ts;
  for (const auto& r : rows) ts.insert(r.t_relax_min);
  if (ts.size() < 2)
    return "Only one value of t_relax_min was run in this preset, so the protocol dependence is "
           "not shown here (not run in this preset).";
  // Per mu: the largest change of phi_c and Z0 between t_relax_min values, against the spread.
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
  if (worst < 0.0) return "No value of mu was run at more than one t_relax_min.";
  if (single)
    return "Across t_relax_min the largest shift of phi_c is " + fmt(worst) + " (at mu = " + worst_mu +
           ", with Z0 moving by " + fmt(worst_z) +
           "), but some (mu, t_relax_min) have a single sample, so the sample spread is unknown "
           "and the protocol dependence is not resolved at this size.";
  return "Across t_relax_min the largest shift of phi_c is " + fmt(worst) + " (at mu = " + worst_mu +
         ", with Z0 moving by " + fmt(worst_z) + "), against a sample spread of up to " + fmt(worst_sp) +
         (worst > 2.0 * worst_sp ? ": the packings depend on the relaxation protocol."
                                 : ": within the sample spread, no protocol dependence resolved.");
}

}  // namespace fj::report
