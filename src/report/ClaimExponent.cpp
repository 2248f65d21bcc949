// Claim 7 (SPEC §6), the exponent a of G_lin - G0 ~ (phi - phi_c)^a: the paper prints 0.52 ±
// 0.01 in the main text and 0.52 ± 0.1 in the supplement; one row judges ours against both.
// Data: ReportData::g0's per_mu: a of each converged fit (errors include phi_c's, dof the fit's),
// combined by the report's one rule (Combine.h).

#include <cmath>

#include "report/ClaimSupport.h"
#include "report/Combine.h"
#include "report/Thresholds.h"

namespace fj::report {

std::vector<ClaimRow> exponent_rows(const ReportData& d) {
  const std::string q = "[7] exponent a of G_lin - G0 ~ dphi^a";
  const std::string paper = "0.52 ± 0.01 (main text), 0.52 ± 0.1 (supplement)";
  const std::string how =
      "fit_g0_dz per_mu: a of each mu whose fit G_lin = G0 + A dphi^a converged, combined by the "
      "report's rule (Combine.h); rule: value, against each of the paper's two readings";
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kGLinMethod | kCompression);
  if (!d.g0) return {absent_row(q, paper, d.sources.g0, how)};
  std::vector<Estimate> parts;
  std::string list;
  for (const auto& r : d.g0->per_mu)
    if (r.converged && std::isfinite(r.a) && r.a_error > 0.0) {
      parts.push_back({r.a, r.a_error, r.dof > 0.0 ? r.dof : INFINITY});
      list += (list.empty() ? "" : ", ") + mu_text(r.mu) + ": " + fmt_pm(r.a, r.a_error);
    }
  const Combined combined = combine(parts);
  if (combined.used == 0)
    return {make_row(q, paper, "—", not_resolved("no converged G0 fit"), how, {d.g0->key}, method)};
  const Estimate est = combined.estimate;
  const Verdict text = judge(est, band_pm(0.52, 0.01)), supplement = judge(est, band_pm(0.52, 0.1));
  // One row, both readings; the outcome is the main text's, the stricter.
  Verdict v = text;
  v.detail = "main text ± 0.01: " + text.text() + "; supplement ± 0.1: " + supplement.text();
  return {make_row(q, paper, fmt_pm(est) + " (" + list + ")", v, how + " (" + combine_text(combined) + ")",
                   {d.g0->key}, method)};
}

}  // namespace fj::report
