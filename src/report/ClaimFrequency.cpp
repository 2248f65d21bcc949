// Claim 6 (SPEC §6): G independent of omega for omega tau < 1e-2; G'' proportional to omega.
// Data: the omega shears at omega_mu and omega_gamma0, grouped by state (sample, phi).

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/LineFit.h"
#include "report/ClaimSupport.h"
#include "report/Combine.h"
#include "report/Thresholds.h"

namespace fj::report {

std::vector<ClaimRow> claim6_rows(const ReportData& d) {
  const std::string q1 = "[6] slope of ln G'' vs ln omega";
  const std::string q2 = "[6] spread of G over omega < 1e-2";
  const std::string how = d.sources.omega + " (mu = " + (d.omega_mu ? fmt(*d.omega_mu) : std::string("?")) +
                          ", gamma0 = " + (d.omega_gamma0 ? fmt(*d.omega_gamma0) : std::string("?")) +
                          "), grouped by state (sample, phi)";
  const std::string method = differs(d.methods, kSize | kPhiCMethod | kCompression);
  if (d.omega.empty())
    return {absent_row(q1, "1 (G'' ∝ omega)", d.sources.omega, how),
            absent_row(q2, "G independent of omega", d.sources.omega, how)};
  std::map<std::pair<std::string, double>, std::vector<const Shear*>> states;
  for (const auto& s : d.omega) states[{s.sample, std::round(s.phi * 1e9) / 1e9}].push_back(&s);
  const double omega_linear = threshold("omega_linear"), band = threshold("ratio_band");
  // G'': a least-squares slope per state with >= 3 omegas of converged shears, combined by the
  // report's one rule (Combine.h); the spread of G over omega < omega_linear per state, judged
  // below ratio_band. The spread is >= 0 by construction: its interval reaching below 0 says
  // its errors exceed it, not that it is large, so the band has no lower end.
  std::vector<Estimate> slopes;
  std::size_t no_log = 0;       // G'' <= 0 has no logarithm: left out of the slope, and counted
  std::size_t unconverged = 0;  // G still moving over its last cycles: left out, and counted
  std::string list, spreads;
  std::vector<Verdict> spread_parts;
  std::vector<std::string> spread_names;
  for (const auto& [state, ss] : states) {
    std::vector<double> x, y;
    std::vector<const Shear*> low;
    for (const Shear* s : ss) {
      if (convergence(s->cycle_g) == Convergence::kNotConverged) {
        ++unconverged;
        continue;
      }
      if (s->omega > 0.0 && s->g_loss > 0.0) {
        x.push_back(std::log(s->omega));
        y.push_back(std::log(s->g_loss));
      } else if (s->omega > 0.0) {
        ++no_log;
      }
      if (s->omega < omega_linear) low.push_back(s);
    }
    if (x.size() >= 3) {
      const analysis::LineFit l = analysis::fit_line(x, y);
      slopes.push_back({l.slope, l.slope_error, static_cast<double>(l.dof)});
      list += (list.empty() ? "" : ", ") + std::string("phi = ") + fmt(state.second) + ": " +
              fmt_pm(l.slope, l.slope_error);
    }
    if (low.size() >= 2) {
      const auto [lo, hi] = std::minmax_element(low.begin(), low.end(),
                                                [](auto* a, auto* b) { return a->g < b->g; });
      double sum = 0.0;
      for (const Shear* s : low) sum += s->g;
      const double m = sum / static_cast<double>(low.size());
      const Estimate spread{((*hi)->g - (*lo)->g) / std::fabs(m),
                            std::hypot((*hi)->g_error(), (*lo)->g_error()) / std::fabs(m)};
      spread_parts.push_back(judge(spread, band_below(band)));
      spread_names.push_back("phi = " + fmt(state.second));
      spreads += (spreads.empty() ? "" : ", ") + spread_names.back() + ": " + fmt_pm(spread);
    }
  }
  std::vector<ClaimRow> rows;
  const auto keys = keys_of(d.omega);
  const double reading = threshold("exponent_reading");
  std::string out;
  if (no_log > 0) out += "; left out: " + std::to_string(no_log) + " with G'' <= 0 (no logarithm)";
  if (unconverged > 0)
    out += "; left out: " + std::to_string(unconverged) + " not converged (G's last two cycles " +
           "differ by more than cycle_converged)";
  const Combined slope = combine(slopes);
  if (slope.used == 0) {
    rows.push_back(make_row(q1, "1 (" + our_reading(band_pm(1.0, reading)) + ")", "—" + out,
                            not_resolved("no state with >= 3 omegas of converged shears"), how, keys,
                            method));
  } else {
    rows.push_back(make_row(q1, "1 (" + our_reading(band_pm(1.0, reading)) + ")",
                            fmt_pm(slope.estimate) + " (" + list + out + ")",
                            judge(slope.estimate, band_pm(1.0, reading)),
                            how + "; least squares of ln G'' on ln omega per state over its "
                                  "converged shears, combined by the report's rule (" +
                                  combine_text(slope) + "); rule: value",
                            keys, method));
  }
  rows.push_back(make_row(q2, "independent of omega (spread < " + fmt(band) + ", our band)",
                          spreads.empty() ? "—" : "(max - min)/mean: " + spreads,
                          spread_parts.empty() ? not_resolved("no state with >= 2 omegas below " +
                                                              fmt(omega_linear))
                                               : all_of(spread_parts, spread_names),
                          how + "; error from each G's change over its last cycle; rule: every "
                                "state's spread 2σ interval below ratio_band",
                          keys, method));
  return rows;
}

}  // namespace fj::report
