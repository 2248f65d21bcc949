// Claim 3 (SPEC §6): at gamma0 = 1e-6, G jumps at phi_c ~ 0.84 (mu = 0.01); at larger gamma0 the
// jump shrinks and G ~ (phi - phi_c). Data: fig3.shear (G at fig3.mu, per gamma0 and phi) and
// fig3.phic (each sample's own phi_c: pipeline::phi_c_of, SamplePhiC.h).
//
// The jump is tested against the continuous alternative (analysis/JumpTest.h): at the smallest
// gamma0, G = J + A dphi^a against G = A (phi - phi_0)^beta with the onset phi_0 anywhere between
// the last unjammed state and phi_c. Reproduced when the continuous model is rejected (its chi2
// exceeds the jump model's by more than jump_delta_chi2) and J's 2σ interval is above 0;
// deviates when the jump model is the one rejected, or J's interval is below 0; not resolved
// otherwise ("a continuous model fits as well").

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/JumpTest.h"
#include "analysis/LineFit.h"
#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

struct Point {
  double dphi, g, error;
};

// The states of one gamma0 relative to their own sample's phi_c, and the smallest gap between
// a sample's last unjammed state and its phi_c.
struct Sweep {
  std::vector<Point> above;  // dphi >= 0
  double gap = INFINITY;
  double g_top = NAN;        // G at the largest phi
};

std::map<double, Sweep> sweeps_of(const std::vector<Shear>& sh, const std::vector<Phic>& phic) {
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
        else w.above.push_back({std::max(d, 0.0), s->g, s->g_error()});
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
  analysis::JumpTestResult fit;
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
  j.fit = analysis::jump_test(x, y, errors ? std::span<const double>(e) : std::span<const double>(),
                              w.gap);
  j.relative = {j.fit.jump / w.g_top, j.fit.jump_error / std::fabs(w.g_top),
                errors ? INFINITY : static_cast<double>(j.fit.dof)};
  j.ok = true;
  return j;
}

}  // namespace

std::vector<ClaimRow> claim3_rows(const ReportData& d) {
  const std::string qa = "[3] jump of G at phi_c, smallest gamma0";
  const std::string qb = "[3] the jump shrinks at larger gamma0";
  const std::string qc = "[3] exponent of G ~ (phi - phi_c) at the largest gamma0";
  const std::string how =
      "fig3.shear at fig3.mu with each sample's own phi_c (fig3.phic); J from G = J + A dphi^a "
      "over the states at and above phi_c, relative to G at the largest phi";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kCompression);
  std::vector<Shear> sh;
  for (const auto& s : d.fig3)
    if (!d.fig3_mu || same_value(s.mu, *d.fig3_mu)) sh.push_back(s);
  if (sh.empty() || d.fig3_phic.empty()) {
    const std::string g = sh.empty() ? "fig3.shear" : "fig3.phic";
    return {absent_row(qa, "discontinuous at phi_c ~ 0.84 (gamma0 = 1e-6)", g, how),
            absent_row(qb, "J(largest gamma0) < J(smallest)", g, how), absent_row(qc, "~1", g, how)};
  }
  std::vector<std::string> keys = keys_of(sh);
  for (const auto& f : d.fig3_phic) keys.push_back(f.key);
  const std::map<double, Sweep> sweeps = sweeps_of(sh, d.fig3_phic);
  std::vector<ClaimRow> rows;

  const double limit = threshold("jump_delta_chi2");
  const auto& [g_small, w_small] = *sweeps.begin();
  const Jump js = jump_of(w_small);
  if (!js.ok) {
    rows.push_back(make_row(qa + " = " + fmt(g_small), "discontinuous (a finite step)", "—",
                            not_resolved(js.problem), how, keys, method));
  } else {
    const Verdict positive = judge(js.relative, band_above(0.0));
    Verdict v;
    const std::string alt = "continuous (phi - phi_0)^" + fmt(js.fit.beta) + ": excess chi2 " +
                            fmt(js.fit.delta);
    if (js.fit.delta < -limit || positive.outcome == Outcome::kDeviates)
      v = deviates(js.fit.delta < -limit ? alt + ", the jump model is the one rejected"
                                         : "J: " + positive.detail);
    else if (js.fit.delta > limit && positive.outcome == Outcome::kReproduced)
      v = reproduced(alt + " > " + fmt(limit) + ", rejected; J: " + positive.detail);
    else
      v = not_resolved(js.fit.delta <= limit ? alt + " <= " + fmt(limit) + ": fits as well"
                                             : "J: " + positive.detail);
    rows.push_back(make_row(qa + " = " + fmt(g_small), "discontinuous (a finite step)",
                            "J/G(top) = " + fmt_pm(js.relative) + " (G = J + A dphi^" +
                                fmt(js.fit.exponent) + ", " + std::to_string(js.fit.n) + " states)",
                            v, how + "; rule: the continuous model rejected by jump_delta_chi2 and "
                                     "J's 2σ interval above 0",
                            keys, method));
  }

  if (sweeps.size() < 2) {
    rows.push_back(make_row(qb, "J(largest gamma0) < J(smallest)", "—",
                            not_resolved("one gamma0 only"), how, keys, method));
  } else {
    const auto& [g_large, w_large] = *sweeps.rbegin();
    const Jump jl = jump_of(w_large);
    if (!js.ok || !jl.ok) {
      rows.push_back(make_row(qb, "J(largest gamma0) < J(smallest)", "—",
                              not_resolved(!js.ok ? js.problem : jl.problem), how, keys, method));
    } else {
      const Estimate diff{jl.relative.value - js.relative.value,
                          std::hypot(jl.relative.error, js.relative.error),
                          std::min(jl.relative.dof, js.relative.dof)};
      rows.push_back(make_row(qb, "J(largest gamma0) < J(smallest)",
                              "J/G(top) at " + fmt(g_large) + ": " + fmt_pm(jl.relative) + " vs at " +
                                  fmt(g_small) + ": " + fmt_pm(js.relative),
                              judge(diff, band_below(0.0)),
                              how + "; rule: the difference's 2σ interval below 0", keys, method));
    }
  }

  // The exponent of G against phi - phi_c at the largest gamma0: weighted least squares of
  // ln G on ln dphi (dphi > 0), with phi_c's error added by refitting at phi_c -/+ its error.
  const auto& largest = sweeps.rbegin()->second;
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
  for (const auto& f : d.fig3_phic) phi_c_error = std::max(phi_c_error, f.phi_c_error);
  const double lo = slope_at(phi_c_error, err_lo, n_lo), hi = slope_at(-phi_c_error, err_hi, n_hi);
  const double systematic = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * std::fabs(hi - lo) : 0.0;
  const Estimate exponent{slope, std::hypot(err, systematic), n >= 3 ? static_cast<double>(n - 2) : NAN};
  const double reading = threshold("exponent_reading");
  rows.push_back(make_row(qc + " = " + fmt(sweeps.rbegin()->first), "~1 (read as 1 ± " + fmt(reading) + ")",
                          fmt_pm(exponent) + " (" + std::to_string(n) + " states)",
                          n < 3 ? not_resolved("fewer than 3 states above phi_c")
                                : judge(exponent, band_pm(1.0, reading)),
                          how + "; exponent = weighted least squares of ln G on ln(phi - phi_c), "
                                "phi_c's error propagated; rule: value",
                          keys, method));
  return rows;
}

}  // namespace fj::report
