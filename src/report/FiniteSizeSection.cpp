#include "report/FiniteSizeSection.h"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "analysis/LineFit.h"
#include "report/MarkdownTable.h"
#include "report/Thresholds.h"
#include "report/Verdict.h"

namespace fj::report {

namespace {

struct Quantity {
  std::string name;
  std::function<std::string(double)> paper;  // the paper's reading at this mu
  std::function<double(const analysis::SizePoint&)> value, error, dof;
};

double sample_dof(double samples) { return samples >= 2 ? samples - 1 : NAN; }

SizeChange change_of(const analysis::SizePoint& small, const analysis::SizePoint& large,
                     const Quantity& q) {
  SizeChange c;
  c.change = q.value(large) - q.value(small);
  const double s = std::hypot(q.error(large), q.error(small));
  if (s > 0.0 && std::isfinite(s)) c.sigmas = std::fabs(c.change) / s;
  // The report's own rule: the change is resolved beyond its 2σ interval, Student-t at the
  // smaller dof of the two (two samples: dof 1, k = 13.97).
  c.dof = std::min(q.dof(large), q.dof(small));
  c.k = std::isfinite(c.dof) ? analysis::coverage_factor(c.dof) : NAN;
  c.moves = std::isfinite(c.sigmas) && std::isfinite(c.k) && c.sigmas > c.k;
  return c;
}

// "0.0013 (2.1σ): still moves with N" / "(0.4σ): within errors" between the two largest N.
std::string shift(const analysis::SizePoint& small, const analysis::SizePoint& large,
                  const Quantity& q) {
  const SizeChange c = change_of(small, large, q);
  if (!std::isfinite(c.change)) return "-";
  if (!std::isfinite(c.sigmas)) return fmt(c.change) + " (no error)";
  if (!std::isfinite(c.k)) return fmt(c.change) + " (" + fmt(c.sigmas) + "σ, dof not known): not resolved";
  return fmt(c.change) + " (" + fmt(c.sigmas) + "σ; 2σ at dof " + fmt(c.dof) + ": " + fmt(c.k) + "σ): " +
         (c.moves ? "still moves with N" : "within errors");
}

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"phi_c",
       [](double mu) { return std::string(mu == 0.01 ? "≃ 0.84" : "falls with μ (Fig S5)"); },
       [](const auto& p) { return p.phi_c; }, [](const auto& p) { return p.phi_c_error; },
       [](const auto& p) { return sample_dof(static_cast<double>(p.samples)); }},
      {"Z0", [](double) { return std::string("falls with μ, > Z_iso = 3 (Fig S7)"); }, [](const auto& p) { return p.z0; },
       [](const auto& p) { return p.z0_error; }, [](const auto& p) { return sample_dof(p.fit_samples); }},
      {"G0", [](double) { return std::string("> 0, falls with μ (Fig 5)"); }, [](const auto& p) { return p.converged ? p.g0 : NAN; },
       [](const auto& p) { return p.g0_error; }, [](const auto& p) { return p.fit_dof; }},
      {"a", [](double) { return std::string("0.52 ± 0.01 (text), ± 0.1 (supplement)"); },
       [](const auto& p) { return p.converged ? p.a : NAN; },
       [](const auto& p) { return p.a_error; }, [](const auto& p) { return p.fit_dof; }},
  };
  return q;
}

}  // namespace

std::optional<SizeChange> size_change(const std::vector<analysis::SizePoint>& points, double mu,
                                      const std::string& quantity) {
  const Quantity* q = nullptr;
  for (const auto& x : quantities())
    if (x.name == quantity) q = &x;
  if (q == nullptr) return std::nullopt;
  std::map<std::int64_t, const analysis::SizePoint*> at;
  std::set<std::int64_t> sizes;
  for (const auto& p : points) {
    sizes.insert(p.n);
    if (std::fabs(p.mu - mu) <= 1e-12 * std::fabs(mu) && p.samples > 0) at[p.n] = &p;
  }
  if (sizes.size() < 2 || at.size() != sizes.size()) return std::nullopt;
  const SizeChange c = change_of(*at.at(*std::next(sizes.rbegin())), *at.at(*sizes.rbegin()), *q);
  if (!std::isfinite(c.change)) return std::nullopt;
  return c;
}

std::string finite_size_section(const std::vector<analysis::SizePoint>& points) {
  std::ostringstream s;
  s << "\n## How the answers move with N\n\n";
  std::set<std::int64_t> sizes;
  std::map<double, std::map<std::int64_t, analysis::SizePoint>> by_mu;
  for (const auto& p : points) sizes.insert(p.n), by_mu[p.mu][p.n] = p;
  std::vector<double> mus;  // the mu that every N has, with samples
  for (const auto& [mu, at] : by_mu) {
    bool all = at.size() == sizes.size();
    for (const auto& [n, p] : at) all = all && p.samples > 0;
    if (all) mus.push_back(mu);
  }
  if (sizes.size() < 2 || mus.empty()) {
    s << "Not run in this preset (finite_size.N is empty).\n";
    return s.str();
  }
  std::vector<std::string> header = {"quantity", "μ"};
  for (std::int64_t n : sizes) header.push_back("N = " + std::to_string(n));
  header.push_back("paper (N = 4000)");
  header.push_back("largest two N: change");
  std::vector<std::vector<std::string>> rows;
  for (const auto& q : quantities())
    for (double mu : mus) {
      const auto& at = by_mu[mu];
      std::vector<std::string> row = {q.name, fmt(mu)};
      for (std::int64_t n : sizes) {
        const auto& p = at.at(n);
        row.push_back(std::isfinite(q.value(p)) ? fmt_pm(q.value(p), q.error(p)) : "not converged");
      }
      row.push_back(q.paper(mu));
      row.push_back(shift(at.at(*std::next(sizes.rbegin())), at.at(*sizes.rbegin()), q));
      rows.push_back(row);
    }
  s << table(header, rows);
  s << "\nSame protocol at every N (the preset's compress and relax keys; find_phic and G_lin by "
       "the static method, SPEC §7); samples: generate.seeds at the preset's N, the first finite_size.samples of them (0: all) at the others. phi_c: mean ± standard "
       "error over the samples; Z0: the fit_g0_dz's mean ± standard error over samples; G0 and a: "
       "the fit G_lin = G0 + A (phi - phi_c)^a at that N, errors including phi_c's. The last "
       "column: the change from the second largest to the largest N, in units of its sigma (the "
       "two errors in quadrature), judged by the report's rule: it still moves with N when it "
       "exceeds the 2σ interval, Student-t at the smaller dof of the two (samples - 1 for phi_c "
       "and Z0, the fit's for G0 and a; two samples: dof 1, 13.97σ); a row that is *within "
       "errors* there is not limited by the system size at that precision. "
       "b1, b2 and c are at the preset's own N only: the finite-size chains end in fit_g0_dz, "
       "and fit_scaling at another N would need Fig 4's shears at that N.\n";
  return s.str();
}

}  // namespace fj::report
