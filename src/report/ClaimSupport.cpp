#include "report/ClaimSupport.h"

#include <algorithm>
#include <cmath>

#include "analysis/LineFit.h"
#include "report/Stats.h"
#include "report/Thresholds.h"

namespace fj::report {

ClaimRow make_row(std::string quantity, std::string paper, std::string ours, Verdict v,
                  std::string how, std::vector<std::string> keys, std::string method) {
  return {std::move(quantity), std::move(paper), std::move(ours), std::move(v), std::move(how),
          std::move(keys), std::move(method), {}, {}};
}

ClaimRow absent_row(std::string quantity, std::string paper, const std::string& group,
                    std::string how) {
  return make_row(std::move(quantity), std::move(paper), "—",
                  not_resolved("not run in this preset: no " + group), std::move(how), {});
}

bool same_value(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

Convergence convergence(const std::vector<double>& cycle_g) {
  const double change = last_cycle_change(cycle_g);
  if (!std::isfinite(change)) return Convergence::kNotKnown;
  return change <= threshold("cycle_converged") * std::fabs(cycle_g.back()) ? Convergence::kConverged
                                                                            : Convergence::kNotConverged;
}

std::string mu_text(double mu) { return "mu = " + fmt(mu); }

Grid grid_of(const std::vector<Shear>& shears) {
  std::map<double, std::map<double, std::vector<const Shear*>>> raw;
  for (const auto& s : shears) {
    auto& by_gamma = raw[s.mu];
    double g0 = s.gamma0;
    for (const auto& [known, v] : by_gamma)
      if (same_value(known, s.gamma0)) g0 = known;
    by_gamma[g0].push_back(&s);
  }
  Grid grid;
  for (const auto& [mu, by_gamma] : raw)
    for (const auto& [gamma0, ss] : by_gamma) {
      std::vector<double> g;
      for (const Shear* s : ss) g.push_back(s->g);
      Estimate e;
      e.value = mean(g);
      if (g.size() >= 2) {
        e.error = standard_error(g);
        e.dof = static_cast<double>(g.size() - 1);
      } else {
        e.error = ss.front()->g_error();
      }
      grid[mu][gamma0] = e;
    }
  return grid;
}

Estimate ratio(const Estimate& a, const Estimate& b) {
  Estimate r;
  r.value = a.value / b.value;
  const double ea = a.error / a.value, eb = b.error / b.value;
  r.error = std::fabs(r.value) * std::sqrt(ea * ea + eb * eb);
  r.dof = std::min(a.dof, b.dof);
  return r;
}

Estimate difference(const Estimate& a, const Estimate& b) {
  return {a.value - b.value, std::hypot(a.error, b.error), std::min(a.dof, b.dof)};
}

std::vector<Shear> at_phi(const std::vector<Shear>& shears, const std::optional<double>& phi) {
  if (!phi) return shears;
  std::vector<Shear> out;
  for (const auto& s : shears)
    if (std::fabs(s.phi - *phi) <= 1e-9) out.push_back(s);
  return out;
}

Estimate trend_in_ln_mu(const std::vector<double>& mu, const std::vector<double>& y,
                        const std::vector<double>& y_error) {
  std::vector<double> x;
  for (double m : mu) x.push_back(std::log(m));
  const bool weighted = !y_error.empty() && std::all_of(y_error.begin(), y_error.end(), [](double e) {
    return std::isfinite(e) && e > 0.0;
  });
  if (x.size() < 3) return {};
  const analysis::LineFit l =
      weighted ? analysis::fit_line(x, y, y_error) : analysis::fit_line(x, y);
  return {l.slope, l.slope_error, static_cast<double>(l.dof)};
}

std::string differs(const Methods& m, unsigned aspects) {
  std::vector<std::string> notes;
  if ((aspects & kSize) && std::isfinite(m.n) && m.n != 4000)
    notes.push_back("N = " + fmt(m.n) + " (paper 4000)");
  if ((aspects & kOmega) && std::isfinite(m.omega) && !same_value(m.omega, 1e-4))
    notes.push_back("omega = " + fmt(m.omega) + " (paper 1e-4)");
  if (aspects & kPhiCMethod) {
    if (m.phi_c == "static")
      notes.push_back("phi_c from the stiffness matrix, gamma0 -> 0 (paper: G at gamma0 = 1e-7)");
    else if (std::isfinite(m.phi_c_gamma0) && !same_value(m.phi_c_gamma0, 1e-7))
      notes.push_back("phi_c tested at gamma0 = " + fmt(m.phi_c_gamma0) + " (paper 1e-7)");
  }
  if ((aspects & kGLinMethod) && m.g_lin == "static")
    notes.push_back("G_lin from the stiffness matrix (paper: extrapolated to gamma0 -> 0)");
  if ((aspects & kCompression) && std::isfinite(m.delta_phi) && !same_value(m.delta_phi, 1e-4))
    notes.push_back("compressed by delta_phi = " + fmt(m.delta_phi) + " (paper 1e-4)");
  if ((aspects & kCompression) && std::isfinite(m.t_relax_min))
    notes.push_back("relaxed >= " + fmt(m.t_relax_min) + " tau per step (paper: until T < T_th)");
  std::string s;
  for (const auto& n : notes) s += (s.empty() ? "" : "; ") + n;
  return s;
}

}  // namespace fj::report
