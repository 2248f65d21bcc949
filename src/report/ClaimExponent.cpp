// Claim 7 (SPEC §6), the exponent a of G_lin - G0 ~ (phi - phi_c)^a: the paper prints 0.52 ±
// 0.01 in the main text and 0.52 ± 0.1 in the supplement; one row judges ours against both.
// Data: fig5.g0's per_mu: a of each converged fit (errors include phi_c's), combined as the
// inverse-variance mean, its error scaled up by sqrt(chi2 / dof) when the a scatter more than
// their errors (then with dof = n - 1).

#include <cmath>

#include "report/ClaimSupport.h"
#include "report/Thresholds.h"

namespace fj::report {

std::vector<ClaimRow> exponent_rows(const ReportData& d) {
  const std::string q = "[7] exponent a of G_lin - G0 ~ dphi^a";
  const std::string paper = "0.52 ± 0.01 (main text), 0.52 ± 0.1 (supplement)";
  const std::string how =
      "fit_g0_dz per_mu: a of each mu whose fit G_lin = G0 + A dphi^a converged, inverse-variance "
      "mean; rule: value, against each of the paper's two readings";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kGLinMethod | kCompression);
  if (!d.g0) return {absent_row(q, paper, "fig5.g0", how)};
  double sw = 0.0, swa = 0.0;
  std::size_t n = 0;
  std::string list;
  for (const auto& r : d.g0->per_mu)
    if (r.converged && std::isfinite(r.a) && r.a_error > 0.0) {
      const double w = 1.0 / (r.a_error * r.a_error);
      sw += w;
      swa += w * r.a;
      ++n;
      list += (list.empty() ? "" : ", ") + mu_text(r.mu) + ": " + fmt_pm(r.a, r.a_error);
    }
  if (n == 0) return {make_row(q, paper, "—", not_resolved("no converged G0 fit"), how, {d.g0->key}, method)};
  const double a = swa / sw;
  double chi2 = 0.0;
  for (const auto& r : d.g0->per_mu)
    if (r.converged && std::isfinite(r.a) && r.a_error > 0.0)
      chi2 += (r.a - a) * (r.a - a) / (r.a_error * r.a_error);
  Estimate est{a, 1.0 / std::sqrt(sw), INFINITY};
  if (n > 1 && chi2 / static_cast<double>(n - 1) > 1.0) {
    est.error *= std::sqrt(chi2 / static_cast<double>(n - 1));
    est.dof = static_cast<double>(n - 1);
  }
  const Verdict text = judge(est, band_pm(0.52, 0.01)), supplement = judge(est, band_pm(0.52, 0.1));
  // One row, both readings; the outcome is the main text's, the stricter.
  Verdict v = text;
  v.detail = "main text ± 0.01: " + text.text() + "; supplement ± 0.1: " + supplement.text();
  return {make_row(q, paper, fmt_pm(est) + " (" + list + ")", v, how, {d.g0->key}, method)};
}

}  // namespace fj::report
