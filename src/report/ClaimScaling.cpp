// Claim 4 (SPEC §6): the scaling collapse G / G_lin = F(gamma0 / (mu^b1 (phi - phi_c)^b2)) with
// b1 ~ 1, b2 ~ 0.9, c ~ 1.13, and A0. Data: ReportData::scaling (errors include phi_c's,
// propagated by fit_scaling). The paper's values with their errors are the bands.
//
// The verdict is the paper's only on the paper's fit (tex 340-345): for every mu, points at each
// of its phi - phi_c = 1e-4, 2e-4, 5e-4, 1e-3, 1e-2 and no other, and the crossover covered (the
// used points' G/G_lin on both sides of crossover_f; with one side only, b1 and A0 trade against
// each other). Any other fit is "not the paper's fit", its value rule's verdict stated beside.

#include <algorithm>
#include <map>
#include <set>

#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

constexpr double kPaperDphi[] = {1e-4, 2e-4, 5e-4, 1e-3, 1e-2};

std::string list_text(const std::set<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + fmt(x);
  return s;
}

// What makes the fit another than the paper's; empty when it is the paper's.
std::string not_the_papers_fit(const Scaling& s) {
  struct PerMu {
    std::set<double> dphi;
    bool above = false, below = false;
  };
  std::map<double, PerMu> by_mu;
  const double midpoint = threshold("crossover_f");
  for (std::size_t i = 0; i < s.point_mu.size(); ++i) {
    if (s.point_reason[i] != 0.0 || i >= s.point_dphi.size()) continue;
    PerMu& m = by_mu[s.point_mu[i]];
    double dphi = s.point_dphi[i];
    for (double p : kPaperDphi)
      if (same_value(dphi, p) || std::fabs(dphi - p) <= 1e-6 * p) dphi = p;
    m.dphi.insert(dphi);
    (s.point_f[i] >= midpoint ? m.above : m.below) = true;
  }
  if (by_mu.empty()) return "no points";
  const std::set<double> paper(std::begin(kPaperDphi), std::end(kPaperDphi));
  std::string why;
  for (const auto& [mu, m] : by_mu) {
    std::string w;
    if (m.dphi != paper) w = "phi - phi_c = " + list_text(m.dphi) + " (paper " + list_text(paper) + ")";
    if (!m.above || !m.below)
      w += std::string(w.empty() ? "" : ", ") + "the crossover not covered (G/G_lin " +
           (m.above ? ">= " : "< ") + fmt(midpoint) + " at every point)";
    if (!w.empty()) why += (why.empty() ? "" : "; ") + mu_text(mu) + ": " + w;
  }
  return why;
}

// The points the fit left out, by fit_scaling's stated rule (ScalingReason): "12 on the second
// plateau, 5 with G <= 0 or G_lin <= 0 (fit_scaling's rule)"; empty when it used them all.
std::string left_out(const Scaling& s) {
  static const char* const names[] = {"", "on the second plateau", "without a G_lin",
                                      "not above phi_c", "with G <= 0 or G_lin <= 0 (fit_scaling's rule)"};
  std::size_t count[5] = {0, 0, 0, 0, 0};
  for (double r : s.point_reason)
    if (r >= 0 && r < 5) ++count[static_cast<int>(r)];
  std::string out;
  for (int k = 1; k < 5; ++k)
    if (count[k] > 0) out += (out.empty() ? "" : ", ") + std::to_string(count[k]) + " " + names[k];
  return out;
}

// How many of the points the fit used come from a shear that did not converge (its last two
// cycles differ by more than cycle_converged: report::convergence), the shear found among the
// report's shears by its state, gamma0 and the preset's omega. The fit keeps them: counted, so
// that the row says on what it rests.
std::size_t unconverged_points(const Scaling& s, const ReportData& d) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.point_f.size(); ++k) {
    if (k >= s.point_reason.size() || s.point_reason[k] != 0.0) continue;  // 0: used
    for (const Shear& sh : d.shears)
      if (sh.sample == s.point_sample[k] && same_value(sh.mu, s.point_mu[k]) &&
          same_value(sh.phi, s.point_phi[k]) && same_value(sh.gamma0, s.point_gamma0[k]) &&
          same_value(sh.omega, d.methods.omega)) {
        if (convergence(sh.cycle_g) == Convergence::kNotConverged) ++n;
        break;
      }
  }
  return n;
}

}  // namespace

std::vector<ClaimRow> scaling_rows(const ReportData& d) {
  struct Par {
    const char* name;
    double paper, paper_error;
  };
  const Par pars[] = {{"b1", 1.00, 0.02}, {"b2", 0.90, 0.02}, {"c = A1", 1.13, 0.02},
                      {"A0", -1.13, 0.22}};
  const std::string how =
      "fit_scaling (Levenberg-Marquardt of G/G_lin = 1/(1 + exp(A0 + A1 ln x)), second plateau "
      "excluded; errors: the fit's, with phi_c's error propagated); rule: value, on the paper's "
      "fit (its dphi grid for every mu, the crossover covered: crossover_f); a point whose shear "
      "did not converge (cycle_converged) is kept by the fit and counted";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kGLinMethod | kCompression);
  const double min_points = threshold("min_scaling_points");
  std::vector<ClaimRow> rows;
  for (const Par& p : pars) {
    const std::string q = std::string("[4] scaling exponent ") + p.name;
    const Band band = band_pm(p.paper, p.paper_error);
    if (!d.scaling) {
      rows.push_back(absent_row(q, band.text, d.sources.scaling, how));
      continue;
    }
    const Scaling& s = *d.scaling;
    const std::string n = p.name;
    const double v = n == "b1" ? s.b1 : n == "b2" ? s.b2 : n == "A0" ? s.a0 : s.c;
    const double e = n == "b1" ? s.b1_error : n == "b2" ? s.b2_error : n == "A0" ? s.a0_error : s.c_error;
    const Estimate est{v, e, s.points > 0 ? s.used - 4.0 : NAN};
    Verdict verdict = !s.converged        ? not_resolved("fit not converged")
                      : s.used < min_points ? not_resolved("only " + fmt(s.used) + " points (< " +
                                                           fmt(min_points) + ")")
                                            : judge(est, band);
    if (const std::string other = not_the_papers_fit(s); !other.empty() && s.converged && s.used >= min_points)
      verdict = not_resolved("not the paper's fit: " + other + "; on this fit: " + verdict.text());
    const std::string out = left_out(s);
    const std::size_t moving = unconverged_points(s, d);
    rows.push_back(make_row(q, band.text,
                            fmt_pm(v, e) + " (" + fmt(s.used) + " of " + fmt(s.points) + " points" +
                                (out.empty() ? "" : "; left out: " + out) +
                                (moving == 0 ? ""
                                             : "; " + std::to_string(moving) +
                                                   " of them from shears not converged, kept") +
                                ")",
                            verdict,
                            how + "; " + fmt(s.used) + " of " + fmt(s.points) +
                                " points used, reduced chi2 " + fmt(s.reduced_chi2),
                            {s.key}, method));
  }
  return rows;
}

}  // namespace fj::report
