// Claim 3 (SPEC §6): at gamma0 = 1e-6, G jumps at phi_c ~ 0.84 (mu = 0.01); at larger gamma0 the
// jump shrinks and G ~ (phi - phi_c). The jump is judged at the paper's gamma0 (jump_gamma0),
// and at a smaller gamma0 of the jump's shears beside it, with their difference: 1e-6 may not be
// in the linear regime at phi_c, and the two rows then say so. Data: the jump shears (G at
// jump_mu, per gamma0 and phi) and jump_phic (each sample's own phi_c: pipeline::phi_c_of,
// SamplePhiC.h).
//
// The jump is tested against the continuous alternative (analysis/JumpFit.h): at the smallest
// gamma0, G = J + A dphi^a against G = A (phi - phi_0)^beta with the onset phi_0 anywhere between
// the last unjammed state and phi_c. Reproduced when the continuous model is rejected (its chi2
// exceeds the jump model's by more than jump_delta_chi2) and J's 2σ interval is above 0;
// deviates when the jump model is the one rejected, or J's interval is below 0; not resolved
// otherwise ("a continuous model fits as well"). J >= 0 (JumpFit.h).
//
// Both models, and the exponent, assume one branch of G(phi) from phi_c on. With the static
// method each sample's saved states show whether that holds (analysis/OnsetWindow.h): where
// states above and below G_th alternate past phi_c, a fitted state inside that onset window
// makes each of the three rows not resolved, with the window stated.

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "analysis/JumpFit.h"
#include "analysis/LineFit.h"
#include "analysis/OnsetWindow.h"
#include "report/ClaimSupport.h"
#include "report/OnsetSection.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

struct Point {
  double dphi, g, error;
  bool in_window;  // inside its sample's onset window (not on one branch of G(phi))
};

// The states of one gamma0 relative to their own sample's phi_c, and the smallest gap between
// a sample's last unjammed state and its phi_c.
struct Sweep {
  std::vector<Point> above;  // dphi >= 0
  double gap = INFINITY;
  double g_top = NAN;        // G at the largest phi
  std::size_t in_window() const {
    return static_cast<std::size_t>(
        std::count_if(above.begin(), above.end(), [](const Point& p) { return p.in_window; }));
  }
};

std::map<double, Sweep> sweeps_of(const std::vector<Shear>& sh, const std::vector<Phic>& phic,
                                  const OnsetWindows& windows) {
  std::map<double, std::map<std::string, std::vector<const Shear*>>> by_gamma;
  for (const auto& s : sh) {
    double g0 = s.gamma0;
    for (const auto& [known, v] : by_gamma)
      if (same_value(known, s.gamma0)) g0 = known;
    by_gamma[g0][s.sample].push_back(&s);
  }
  std::map<double, Sweep> out;
  for (auto& [gamma0, samples] : by_gamma) {
    Sweep w;
    double top_phi = -INFINITY;
    for (auto& [sample, ss] : samples) {
      const PhiC pc = phi_c_of(sample, ss.front()->mu, phic);
      if (!std::isfinite(pc.value)) continue;
      double below = -INFINITY;
      for (const Shear* s : ss) {
        const double d = s->phi - pc.value;
        if (d < -1e-9) below = std::max(below, s->phi);
        else w.above.push_back({std::max(d, 0.0), s->g, s->g_error(), in_onset_window(windows, sample, s->phi)});
        if (s->phi > top_phi) {
          top_phi = s->phi;
          w.g_top = s->g;
        }
      }
      if (std::isfinite(below)) w.gap = std::min(w.gap, pc.value - below);
    }
    out[gamma0] = w;
  }
  return out;
}

struct Jump {
  analysis::JumpFitResult fit;
  Estimate relative;  // J / G_top
  bool ok = false;
  std::string problem;
};

Jump jump_of(const Sweep& w) {
  Jump j;
  if (w.above.size() < 4 || !std::isfinite(w.gap)) {
    j.problem = std::to_string(w.above.size()) + " states at or above phi_c" +
                (std::isfinite(w.gap) ? "" : ", none below it") + " (need 4 and one below)";
    return j;
  }
  std::vector<double> x, y, e;
  bool errors = true;
  for (const auto& p : w.above) {
    x.push_back(p.dphi);
    y.push_back(p.g);
    e.push_back(p.error);
    errors = errors && std::isfinite(p.error) && p.error > 0.0;
  }
  j.fit = analysis::fit_jump(x, y, errors ? std::span<const double>(e) : std::span<const double>(),
                              w.gap);
  j.relative = {j.fit.jump / w.g_top, j.fit.jump_error / std::fabs(w.g_top),
                errors ? INFINITY : static_cast<double>(j.fit.dof)};
  j.ok = true;
  return j;
}

}  // namespace

std::vector<ClaimRow> claim3_rows(const ReportData& d) {
  const std::string qa = "[3] jump of G at phi_c";
  const std::string qb = "[3] the jump shrinks at larger gamma0";
  const std::string qc = "[3] exponent of G ~ (phi - phi_c) at the paper's gamma0";
  const std::string how = d.sources.jump + " at " + d.sources.jump_mu + " with each sample's own phi_c (" +
                          d.sources.jump_phic +
                          "); J from G = J + A dphi^a over the states at and above phi_c, relative to G "
                          "at the largest phi";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kCompression);
  std::vector<Shear> sh;
  for (const auto& s : d.jump)
    if (!d.jump_mu || same_value(s.mu, *d.jump_mu)) sh.push_back(s);
  if (sh.empty() || d.jump_phic.empty()) {
    const std::string& g = sh.empty() ? d.sources.jump : d.sources.jump_phic;
    return {absent_row(qa, "discontinuous at phi_c ~ 0.84 (gamma0 = 1e-6)", g, how),
            absent_row(qb, "J(largest gamma0) < J(1e-6)", g, how), absent_row(qc, "~1", g, how)};
  }
  std::vector<std::string> keys = keys_of(sh);
  for (const auto& f : d.jump_phic) keys.push_back(f.key);
  const OnsetWindows windows = onset_windows(d.jump_phic, d.statics);
  const std::map<double, Sweep> sweeps = sweeps_of(sh, d.jump_phic, windows);
  std::vector<ClaimRow> rows;
  // Not one branch: the verdict of a row whose fitted states lie in an onset window.
  const std::string window = onset_window_text(windows);
  auto on_branch = [&](const Sweep& w, const Verdict& v) {
    const std::size_t k = w.in_window();
    if (k == 0) return v;
    return not_resolved("non-monotone onset: " + std::to_string(k) + " of the " +
                        std::to_string(w.above.size()) +
                        " states at or above phi_c in the onset window, where saved states above "
                        "and below G_th alternate; the fit needs one branch of G(phi)");
  };
  const std::string window_note = window.empty() ? "" : "; " + window;

  const double limit = threshold("jump_delta_chi2");
  const std::string rule = "; rule: the continuous model rejected by jump_delta_chi2 and J's 2σ "
                           "interval above 0";
  auto jump_verdict = [&](const Jump& j) {
    const Verdict positive = judge(j.relative, band_above(0.0));
    const std::string alt = "continuous (phi - phi_0)^" + fmt(j.fit.beta) + ": excess chi2 " +
                            fmt(j.fit.delta);
    if (j.fit.delta < -limit || positive.outcome == Outcome::kDeviates)
      return deviates(j.fit.delta < -limit ? alt + ", the jump model is the one rejected"
                                           : "J: " + positive.detail);
    if (j.fit.delta > limit && positive.outcome == Outcome::kReproduced)
      return reproduced(alt + " > " + fmt(limit) + ", rejected; J: " + positive.detail);
    return not_resolved(j.fit.delta <= limit ? alt + " <= " + fmt(limit) + ": fits as well"
                                             : "J: " + positive.detail);
  };
  auto jump_text = [&](const Jump& j) {
    return "J/G(top) = " + fmt_pm(j.relative) + " (G = J + A dphi^" + fmt(j.fit.exponent) + ", " +
           std::to_string(j.fit.n) + " states" + window_note + ")";
  };
  const std::string paper_jump = "discontinuous (a finite step) at gamma0 = 1e-6";
  const double jump_gamma0 = threshold("jump_gamma0");
  const auto at_jump = std::find_if(sweeps.begin(), sweeps.end(),
                                    [&](const auto& s) { return same_value(s.first, jump_gamma0); });
  std::optional<Jump> jp;  // at the paper's gamma0
  if (at_jump == sweeps.end()) {
    rows.push_back(make_row(qa + " at the paper's gamma0 = " + fmt(jump_gamma0), paper_jump, "—",
                            not_tested("no " + d.sources.jump + " at gamma0 = " + fmt(jump_gamma0)), how, keys, method));
  } else {
    jp = jump_of(at_jump->second);
    rows.push_back(make_row(qa + " at the paper's gamma0 = " + fmt(jump_gamma0), paper_jump, jp->ok ? jump_text(*jp) : "—",
                            jp->ok ? on_branch(at_jump->second, jump_verdict(*jp)) : not_resolved(jp->problem),
                            how + rule, keys, method));
  }
  // A smaller gamma0 beside it: the same rule, and the two J compared.
  const auto& [g_small, w_small] = *sweeps.begin();
  const Jump js = jump_of(w_small);
  if (g_small < jump_gamma0 * (1 - 1e-9)) {
    std::string beside;
    if (js.ok && jp && jp->ok) {
      const Estimate diff = difference(jp->relative, js.relative);
      const Verdict agree = judge(diff, band_pm(0.0, 0.0));
      beside = "; beside " + fmt(jump_gamma0) + ": J/G(top) there minus here = " + fmt_pm(diff) +
               (agree.outcome == Outcome::kDeviates
                    ? ": they differ, so gamma0 = " + fmt(jump_gamma0) + " is not in the linear regime at phi_c"
                    : ": not resolved apart");
    }
    rows.push_back(make_row(qa + " at the smallest gamma0 = " + fmt(g_small) + " (below the paper's)",
                            paper_jump + " (linear limit)", js.ok ? jump_text(js) + beside : "—",
                            js.ok ? on_branch(w_small, jump_verdict(js)) : not_resolved(js.problem),
                            how + rule, keys, method));
  }

  // The jump shrinks: J at the largest gamma0 against J at the paper's gamma0 (the smallest
  // when the preset has not the paper's).
  const Jump& j_ref = jp && jp->ok ? *jp : js;
  const double g_ref = jp && jp->ok ? jump_gamma0 : g_small;
  const Sweep& w_ref = jp && jp->ok ? at_jump->second : w_small;
  if (sweeps.size() < 2) {
    rows.push_back(make_row(qb, "J(largest gamma0) < J(1e-6)", "—",
                            not_resolved("one gamma0 only"), how, keys, method));
  } else {
    const auto& [g_large, w_large] = *sweeps.rbegin();
    const Jump jl = jump_of(w_large);
    if (!j_ref.ok || !jl.ok) {
      rows.push_back(make_row(qb, "J(largest gamma0) < J(1e-6)", "—",
                              not_resolved(!j_ref.ok ? j_ref.problem : jl.problem), how, keys, method));
    } else {
      const Estimate diff = difference(jl.relative, j_ref.relative);
      rows.push_back(make_row(qb, "J(largest gamma0) < J(1e-6)",
                              "J/G(top) at " + fmt(g_large) + ": " + fmt_pm(jl.relative) + " vs at " +
                                  fmt(g_ref) + ": " + fmt_pm(j_ref.relative) + window_note,
                              on_branch(w_large.in_window() ? w_large : w_ref, judge(diff, band_below(0.0))),
                              how + "; rule: the difference's 2σ interval below 0", keys, method));
    }
  }

  // The exponent of G against phi - phi_c at the paper's gamma0 (jump_exponent_gamma0): weighted
  // least squares of ln G on ln dphi (dphi > 0), with phi_c's error added by refitting at
  // phi_c -/+ its error. A preset without that gamma0 does not test it.
  const double paper_gamma0 = threshold("jump_exponent_gamma0");
  const auto at_paper = std::find_if(sweeps.begin(), sweeps.end(),
                                     [&](const auto& s) { return same_value(s.first, paper_gamma0); });
  if (at_paper == sweeps.end()) {
    rows.push_back(make_row(qc + " = " + fmt(paper_gamma0),
                            "~1 (" + our_reading(band_pm(1.0, threshold("exponent_reading"))) + ")", "—",
                            not_tested("no " + d.sources.jump + " at gamma0 = " +
                                         fmt(paper_gamma0) + " (largest " + fmt(sweeps.rbegin()->first) + ")"),
                            how, keys, method));
    return rows;
  }
  const auto& largest = at_paper->second;
  auto slope_at = [&](double shift, double& error, std::size_t& n) -> double {
    std::vector<double> x, y, e;
    bool errors = true;
    for (const auto& p : largest.above)
      if (p.dphi + shift > 1e-12 && p.g > 0.0) {
        x.push_back(std::log(p.dphi + shift));
        y.push_back(std::log(p.g));
        e.push_back(p.error / p.g);
        errors = errors && std::isfinite(p.error) && p.error > 0.0;
      }
    n = x.size();
    if (x.size() < 3) return NAN;
    const analysis::LineFit l = errors ? analysis::fit_line(x, y, e) : analysis::fit_line(x, y);
    error = l.slope_error;
    return l.slope;
  };
  double err = NAN, err_lo = NAN, err_hi = NAN;
  std::size_t n = 0, n_lo = 0, n_hi = 0;
  const double slope = slope_at(0.0, err, n);
  double phi_c_error = 0.0;
  for (const auto& f : d.jump_phic) phi_c_error = std::max(phi_c_error, f.phi_c_error);
  const double lo = slope_at(phi_c_error, err_lo, n_lo), hi = slope_at(-phi_c_error, err_hi, n_hi);
  const double systematic = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * std::fabs(hi - lo) : 0.0;
  const Estimate exponent{slope, std::hypot(err, systematic), n >= 3 ? static_cast<double>(n - 2) : NAN};
  const double reading = threshold("exponent_reading");
  rows.push_back(make_row(qc + " = " + fmt(at_paper->first), "~1 (" + our_reading(band_pm(1.0, reading)) + ")",
                          fmt_pm(exponent) + " (" + std::to_string(n) + " states" + window_note + ")",
                          n < 3 ? not_resolved("fewer than 3 states above phi_c")
                                : on_branch(largest, judge(exponent, band_pm(1.0, reading))),
                          how + "; exponent = weighted least squares of ln G on ln(phi - phi_c), "
                                "phi_c's error propagated; rule: value",
                          keys, method));
  return rows;
}

}  // namespace fj::report
