// Claim 5, the jamming point (SPEC §6): phi_c(mu) falls with mu, phi_c ~ 0.84 at mu = 0.01, Z0
// falls from ~4 with mu. Data: mu_phic (jump_phic when mu_phic is empty): per mu the mean over
// samples; phi_c's error is the larger of the standard error over samples and its grid step /
// sqrt 12 (it is only known to the compression's step); Z0's the standard error over samples.

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "report/ClaimSupport.h"
#include "report/Stats.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

struct MuMeans {
  double mu = 0;
  Estimate phi_c, z0;
  std::size_t samples = 0;
  std::vector<std::string> keys;
};

std::vector<MuMeans> means_by_mu(const std::vector<Phic>& src) {
  std::map<double, std::vector<const Phic*>> by_mu;
  for (const auto& f : src) by_mu[f.mu].push_back(&f);
  std::vector<MuMeans> out;
  for (const auto& [mu, fs] : by_mu) {
    MuMeans m;
    m.mu = mu;
    std::vector<double> pc, z;
    double grid = 0.0;
    for (const Phic* f : fs) {
      pc.push_back(f->phi_c);
      z.push_back(f->z0);
      grid = std::max(grid, f->phi_c_error);
      m.keys.push_back(f->key);
    }
    m.samples = fs.size();
    const double se_pc = fs.size() > 1 ? standard_error(pc) : 0.0;
    // The grid error, when it dominates, is a uniform distribution's: Gaussian enough.
    m.phi_c = {mean(pc), std::max(se_pc, grid),
               se_pc > grid ? static_cast<double>(fs.size() - 1) : INFINITY};
    m.z0 = {mean(z), fs.size() > 1 ? standard_error(z) : NAN,
            fs.size() > 1 ? static_cast<double>(fs.size() - 1) : NAN};
    out.push_back(m);
  }
  return out;
}

// "Z0(mu) continuously decreases with increasing mu from the isostatic value, 4": judged as what
// it says, not as a slope in ln mu (which reads "falls" across a peak). Two rows over the
// frictional mu in ascending order: Z0 at the smallest mu, when it is at most small_mu_z0,
// against 4 ± z0_reading; and every step Z0(mu_i+1) - Z0(mu_i) below 0 (errors in quadrature).
std::vector<ClaimRow> z0_fall_rows(const std::vector<MuMeans>& m, const std::string& group,
                                   const std::string& method) {
  const std::string qa = "[5] Z0 as mu -> 0", qb = "[5] Z0 falls monotonically with mu";
  const std::string pa = "4, the frictionless isostatic value (Fig S7)";
  const std::string pb = "continuously decreases with mu (Fig S7)";
  std::vector<std::string> keys;
  for (const MuMeans& x : m) keys.insert(keys.end(), x.keys.begin(), x.keys.end());
  std::vector<ClaimRow> rows;
  const double small = threshold("small_mu_z0");
  const Band b = band_pm(4.0, threshold("z0_reading"));
  if (m.empty())
    rows.push_back(make_row(qa, pa, "—", not_resolved("no frictional find_phic"), group, keys, method));
  else if (m.front().mu > small * (1 + 1e-9))
    rows.push_back(make_row(qa, pa, "smallest mu = " + fmt(m.front().mu),
                            not_tested("no mu <= " + fmt(small)),
                            group + ": Z0 at the smallest frictional mu", keys, method));
  else
    rows.push_back(make_row(qa + " (" + mu_text(m.front().mu) + ")", pa + ", " + our_reading(b),
                            fmt_pm(m.front().z0), judge(m.front().z0, b),
                            group + ": Z0 at the smallest frictional mu (mean over samples, its "
                                    "standard error); rule: value",
                            m.front().keys, method));
  rows.back().rests_on = {{"Z0"}, {m.empty() ? 0.0 : m.front().mu}};
  // A trend needs min_trend_mu values, as phi_c's and G0's do: one step is not a trend.
  const auto min_mu = static_cast<std::size_t>(threshold("min_trend_mu"));
  if (m.size() < 2) {
    rows.push_back(make_row(qb, pb, "—", not_resolved("fewer than 2 frictional mu"), group, keys, method));
  } else {
    std::vector<Verdict> parts;
    std::vector<std::string> names;
    std::string list;
    for (std::size_t i = 0; i + 1 < m.size(); ++i) {
      const Estimate& a = m[i].z0;
      const Estimate& c = m[i + 1].z0;
      const Estimate step = difference(c, a);
      parts.push_back(judge(step, band_below(0.0)));
      names.push_back(fmt(m[i].mu) + " -> " + fmt(m[i + 1].mu));
      list += (list.empty() ? "" : ", ") + names.back() + ": " + fmt_pm(step);
    }
    rows.push_back(make_row(qb, pb, "steps of Z0: " + list,
                            m.size() < min_mu ? not_resolved(std::to_string(m.size()) + " values of mu (< " +
                                                             std::to_string(min_mu) + ")")
                                              : all_of(parts, names),
                            group + ": Z0(mu_i+1) - Z0(mu_i) over consecutive frictional mu, errors "
                                    "in quadrature; rule: at least min_trend_mu values of mu, and "
                                    "every step's 2σ interval below 0 (deviates when a step rises "
                                    "beyond its interval)",
                            keys, method));
  }
  rows.back().rests_on = {{"Z0"}, {}, true};
  return rows;
}

}  // namespace

std::vector<ClaimRow> phic_rows(const ReportData& d) {
  const std::vector<Phic>& src = d.mu_phic.empty() ? d.jump_phic : d.mu_phic;
  const std::string& group = d.mu_phic.empty() ? d.sources.jump_phic : d.sources.mu_phic;
  const std::string method = differs(d.methods, kSize | kOmega | kPhiCMethod | kCompression);
  std::vector<ClaimRow> rows;
  if (src.empty()) {
    rows.push_back(absent_row("[5] phi_c(mu)", "~0.84 at mu = 0.01; falls with mu (Fig S5)",
                              d.sources.mu_phic, "find_phic"));
    rows.push_back(absent_row("[5] Z0(mu)", "falls from ~4 with mu (Fig S7)", d.sources.mu_phic, "find_phic"));
    return rows;
  }
  const std::vector<MuMeans> means = means_by_mu(src);
  const std::string how = group + ": per mu the mean over samples of find_phic's phi_c and Z0 "
                                  "(rattlers removed); phi_c's error the larger of the standard "
                                  "error and the grid step / sqrt 12, Z0's the standard error";
  const double phi_reading = threshold("phi_c_reading"), z_reading = threshold("z0_reading");
  for (const MuMeans& m : means) {
    const std::string n =
        " (" + std::to_string(m.samples) + (m.samples == 1 ? " sample)" : " samples)");
    if (same_value(m.mu, 0.01)) {
      const Band b = band_pm(0.84, phi_reading);
      rows.push_back(make_row("[3,5] phi_c(" + mu_text(m.mu) + ")", "~0.84 (" + our_reading(b) + ")",
                              fmt_pm(m.phi_c) + n, judge(m.phi_c, b), how + "; rule: value",
                              m.keys, method));
    } else {
      rows.push_back(make_row("[5] phi_c(" + mu_text(m.mu) + ")", "not quoted (Fig S5 only)",
                              fmt_pm(m.phi_c) + n, no_paper_value("trend: see claim 5"), how,
                              m.keys, method));
    }
    rows.back().rests_on = {{"phi_c"}, {m.mu}};
    const bool frictionless = m.mu == 0.0;
    const Band zb = band_pm(4.0, z_reading);
    rows.push_back(make_row("[5] Z0(" + mu_text(m.mu) + ")",
                            frictionless ? "4 (isostatic, frictionless; " + our_reading(zb) + ")"
                                         : "not quoted (Fig S7 only)",
                            fmt_pm(m.z0) + n,
                            frictionless ? judge(m.z0, zb) : no_paper_value("trend: see claim 5"),
                            how + (frictionless ? "; rule: value" : ""), m.keys, method));
    rows.back().rests_on = {{"Z0"}, {m.mu}};
  }
  std::vector<MuMeans> frictional;
  for (const MuMeans& m : means)
    if (m.mu > 0.0) frictional.push_back(m);
  for (ClaimRow& r : z0_fall_rows(frictional, group, method)) rows.push_back(std::move(r));
  // phi_c's trend in ln mu of the per-mu means, weighted by their errors.
  const auto min_mu = static_cast<std::size_t>(threshold("min_trend_mu"));
  std::vector<double> mu, y, e;
  std::vector<std::string> keys;
  for (const MuMeans& m : frictional) {
    mu.push_back(m.mu);
    y.push_back(m.phi_c.value);
    e.push_back(m.phi_c.error);
    keys.insert(keys.end(), m.keys.begin(), m.keys.end());
  }
  const Estimate slope = trend_in_ln_mu(mu, y, e);
  rows.push_back(make_row(
      "[5] phi_c falls with mu", "falls (Fig S5)",
      mu.size() < min_mu ? "—"
                         : "d/d ln mu = " + fmt_pm(slope) + " over " + std::to_string(mu.size()) + " mu",
      mu.size() < min_mu ? not_resolved(std::to_string(mu.size()) + " values of mu (< " +
                                        std::to_string(min_mu) + ")")
                         : judge(slope, band_below(0.0)),
      group + ": weighted least squares of the per-mu means on ln mu over mu > 0; rule: the "
              "slope's 2σ interval below 0",
      keys, method));
  rows.back().rests_on = {{"phi_c"}, {}, true};
  return rows;
}

}  // namespace fj::report
