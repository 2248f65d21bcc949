// Claim 5, G0 (SPEC §6): G0(mu) > 0, largest as mu -> 0 and falling with mu, and G0
// proportional to Z0 - 3. Data: ReportData::g0's per_mu table: G0 of each converged fit
// G_lin = G0 + A dphi^a (errors include phi_c's), and Z0 with its error over samples.

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/LineFit.h"
#include "report/ClaimSupport.h"
#include "report/Stats.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

// G0 as the static limit at phi_c, per mu > 0 (issue 37): each sample's G_static at its own
// phi_c (find_phic's first balanced state above G_th), the mean over samples; its error the
// larger of their standard error (dof samples - 1) and the change of G_static over the first
// save step above phi_c / sqrt 12 (phi_c is known to a step, and G there to that change).
struct StaticG0 {
  double mu = 0;
  Estimate g0;
  std::size_t samples = 0;
  std::vector<std::string> keys;
};

std::vector<StaticG0> static_g0(const std::vector<Phic>& phic, const std::vector<StaticState>& statics) {
  std::map<double, std::vector<std::pair<double, double>>> by_mu;  // mu -> (G at phi_c, step change)
  std::map<double, std::vector<std::string>> keys;
  for (const Phic& f : phic) {
    if (f.mu <= 0.0) continue;
    const StaticState* at = nullptr;
    const StaticState* next = nullptr;
    for (const StaticState& st : statics) {
      if (st.sample != f.sample) continue;
      if (std::fabs(st.phi - f.phi_c) <= 1e-9) at = &st;
      else if (st.phi > f.phi_c && (!next || st.phi < next->phi)) next = &st;
    }
    if (!at) continue;
    by_mu[f.mu].emplace_back(at->g, next ? std::fabs(next->g - at->g) : NAN);
    keys[f.mu].push_back(at->key);
  }
  std::vector<StaticG0> out;
  for (const auto& [mu, v] : by_mu) {
    std::vector<double> g;
    double step = 0.0;
    for (const auto& [gi, si] : v) {
      g.push_back(gi);
      if (std::isfinite(si)) step = std::max(step, si);
    }
    const double se = g.size() > 1 ? standard_error(g) : 0.0, grid = step / std::sqrt(12.0);
    out.push_back({mu, {mean(g), std::max(se, grid), se > grid ? static_cast<double>(g.size() - 1) : INFINITY},
                   g.size(), keys[mu]});
  }
  return out;
}

}  // namespace

std::vector<ClaimRow> claim5_g0_rows(const ReportData& d) {
  const std::string howg = "fit_g0_dz per_mu: G0 of each converged fit G_lin = G0 + A dphi^a";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kGLinMethod | kCompression);
  const std::string q1 = "[5] G0(mu) > 0", q2 = "[5] G0 falls with mu", q3 = "[5] G0 ∝ Z0 - 3";
  if (!d.g0)
    return {absent_row(q1, "> 0 for every mu", d.sources.g0, howg),
            absent_row(q2, "falls, largest as mu -> 0", d.sources.g0, howg),
            absent_row(q3, "proportional (Fig S6)", d.sources.g0, howg)};
  const std::vector<std::string> k = {d.g0->key};
  std::vector<ClaimRow> rows;
  std::vector<const G0Row*> fitted;
  for (const auto& r : d.g0->per_mu)
    if (r.mu > 0.0 && r.converged && std::isfinite(r.g0)) fitted.push_back(&r);

  // (1) every G0 above 0.
  std::vector<Verdict> parts;
  std::vector<std::string> names;
  std::string list;
  for (const G0Row* r : fitted) {
    parts.push_back(judge({r->g0, r->g0_error, r->dof > 0 ? r->dof : NAN}, band_above(0.0)));
    names.push_back(mu_text(r->mu));
    list += (list.empty() ? "" : ", ") + mu_text(r->mu) + ": " + fmt_pm(r->g0, r->g0_error);
  }
  rows.push_back(make_row(q1, "> 0 for every mu", list.empty() ? "—" : list,
                          fitted.empty() ? not_resolved("no converged G0 fit") : all_of(parts, names),
                          howg + "; rule: every G0's 2σ interval (t, the fit's dof) above 0", k,
                          method));

  // (1') the same from the static limit at phi_c, and where it and the fit disagree: the fit's
  // free exponent trades G0 against a.
  {
    const std::string q = "[5] G0(mu) > 0, as the static limit at phi_c";
    const std::vector<Phic>& phic = d.mu_phic.empty() ? d.jump_phic : d.mu_phic;
    const std::vector<StaticG0> st = static_g0(phic, d.statics);
    std::vector<Verdict> sparts;
    std::vector<std::string> snames, skeys;
    std::string slist, disagree;
    std::size_t compared = 0;
    for (const StaticG0& x : st) {
      sparts.push_back(judge(x.g0, band_above(0.0)));
      snames.push_back(mu_text(x.mu));
      skeys.insert(skeys.end(), x.keys.begin(), x.keys.end());
      slist += (slist.empty() ? "" : ", ") + mu_text(x.mu) + ": " + fmt_pm(x.g0) + " (" +
               std::to_string(x.samples) + (x.samples == 1 ? " sample)" : " samples)");
      for (const G0Row* r : fitted)
        if (same_value(r->mu, x.mu)) {
          ++compared;
          const Estimate diff =
              difference({r->g0, r->g0_error, r->dof > 0 ? r->dof : INFINITY}, x.g0);
          if (judge(diff, band_pm(0.0, 0.0)).outcome == Outcome::kDeviates)
            disagree += (disagree.empty() ? "" : ", ") + mu_text(x.mu) + ": fit minus static " + fmt_pm(diff);
        }
    }
    rows.push_back(make_row(
        q, "> 0 for every mu",
        slist.empty() ? "—"
                      : slist + (compared == 0        ? "; no converged fit to compare"
                                 : disagree.empty() ? "; the fit's G0 agrees within 2σ"
                                                    : "; the fit's G0 disagrees: " + disagree),
        st.empty() ? not_resolved("no balanced state at a sample's phi_c in static.linear") : all_of(sparts, snames),
        "static.linear at each sample's phi_c (" + (d.mu_phic.empty() ? d.sources.jump_phic : d.sources.mu_phic) +
            "): G_static of the first balanced state above G_th, mean over samples; error the larger "
            "of the standard error and G_static's change over the first save step / sqrt 12; rule: "
            "every 2σ interval above 0; beside it, the fit's G0 minus this (2σ)",
        skeys, method));
  }

  // (2) the weighted trend of G0 against ln mu.
  std::vector<double> mu, g0, err;
  for (const G0Row* r : fitted) {
    mu.push_back(r->mu);
    g0.push_back(r->g0);
    err.push_back(r->g0_error);
  }
  const auto min_mu = static_cast<std::size_t>(threshold("min_trend_mu"));
  const Estimate slope = trend_in_ln_mu(mu, g0, err);
  rows.push_back(make_row(q2, "falls, largest as mu -> 0",
                          mu.size() < min_mu ? "—"
                                             : "d G0 / d ln mu = " + fmt_pm(slope) + " over " +
                                                   std::to_string(mu.size()) + " mu",
                          mu.size() < min_mu ? not_resolved(std::to_string(mu.size()) +
                                                            " converged mu (< " +
                                                            std::to_string(min_mu) + ")")
                                             : judge(slope, band_below(0.0)),
                          howg + "; weighted least squares of G0 on ln mu; rule: the slope's 2σ "
                                 "interval below 0",
                          k, method));

  // (3) G0 = c + s (Z0 - 3): s above 0, and c within proportionality_resolution of the largest
  // G0 of 0 (a line through the origin).
  if (fitted.size() < min_mu) {
    rows.push_back(make_row(q3, "proportional (Fig S6)", "—",
                            not_resolved(std::to_string(fitted.size()) + " converged mu (< " +
                                         std::to_string(min_mu) + ")"),
                            howg, k, method));
    return rows;
  }
  // The line is fit_g0_dz's (fit/line), the one Fig S6 draws: not refitted here.
  double top = 0.0;
  for (const G0Row* r : fitted) top = std::max(top, r->g0);
  const G0Line& line = d.g0->line;
  if (!std::isfinite(line.slope)) {
    rows.push_back(make_row(q3, "proportional (Fig S6)", "—",
                            not_resolved("fit_g0_dz stored no line (Z0 - 3 the same at every mu, "
                                         "or fewer than 2 converged mu)"),
                            howg, k, method));
    return rows;
  }
  const double dof = line.dof;
  const double resolution = threshold("proportionality_resolution") * top;
  const Verdict v = all_of({judge({line.slope, line.slope_error, dof}, band_above(0.0)),
                            judge({line.intercept, line.intercept_error, dof},
                                  band_pm(0.0, resolution))},
                           {"slope", "intercept"});
  rows.push_back(make_row(q3, "proportional (Fig S6; no slope quoted)",
                          "G0 = (" + fmt_pm(line.intercept, line.intercept_error) + ") + (" +
                              fmt_pm(line.slope, line.slope_error) + ") (Z0 - 3) over " +
                              fmt(line.n) + " mu",
                          v,
                          howg + " and their Z0 (mean over samples); fit_g0_dz's fit/line, "
                                 "weighted by G0's errors, the line Fig S6 draws; rule: slope's 2σ interval above 0 and the "
                                 "intercept's within 0 ± proportionality_resolution x max G0",
                          k, method));
  return rows;
}

}  // namespace fj::report
