#include "figures/FigureTables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

#include "figures/FiniteSizeTable.h"
#include "pipeline/FitInputs.h"
#include "pipeline/LinearArtifact.h"
#include "pipeline/StageCli.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::figures {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using pipeline::PhicInput;
using pipeline::ShearInput;

std::vector<ShearInput> shears(const FigureInputs& in, const std::string& group) {
  std::vector<ShearInput> out;
  for (const store::Artifact* a : in.group(group, "shear")) out.push_back(pipeline::shear_input(*a));
  return out;
}

std::vector<PhicInput> phics(const FigureInputs& in, const std::string& group, bool required) {
  std::vector<PhicInput> out;
  for (const store::Artifact* a : in.group(group, "find_phic", required))
    out.push_back(pipeline::phic_input(*a));
  return out;
}

std::vector<pipeline::LinearInput> linears(const FigureInputs& in, const std::string& group) {
  std::vector<pipeline::LinearInput> out;
  for (const store::Artifact* a : in.group(group, "linear", false))
    out.push_back(pipeline::linear_input(*a));
  return out;
}

const pipeline::LinearInput* linear_of(const std::vector<pipeline::LinearInput>& l,
                                       const std::string& sample) {
  for (const auto& x : l)
    if (x.sample == sample) return &x;
  return nullptr;
}

// The one artifact of a group (fits: fig4, fig5, S6, S8).
const store::Artifact& single(const FigureInputs& in, const std::string& group,
                              const std::string& stage) {
  const auto g = in.group(group, stage);
  if (g.size() != 1)
    throw pipeline::InputError(in.manifest_name() + ": group '" + group + "' must hold one " +
                               stage + " artifact, not " + std::to_string(g.size()));
  return *g.front();
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

// Distinct values, sorted (descending when asked), equal to 1e-9 relative.
std::vector<double> distinct(std::vector<double> v, bool descending) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || !same(out.back(), x)) out.push_back(x);
  if (descending) std::reverse(out.begin(), out.end());
  return out;
}

// The shears for which `keep` holds, ordered by the member `by` (ties keep the input order).
template <class Keep>
std::vector<ShearInput> rows_where(const std::vector<ShearInput>& s, Keep keep,
                                   double ShearInput::*by) {
  std::vector<ShearInput> rows;
  for (const auto& r : s)
    if (keep(r)) rows.push_back(r);
  std::stable_sort(rows.begin(), rows.end(),
                   [by](const auto& a, const auto& b) { return a.*by < b.*by; });
  return rows;
}

// The phi_c of a shear's own sample; InputError naming the shear when that find_phic is absent.
double own_phi_c(const FigureInputs& in, const std::vector<PhicInput>& phic, const ShearInput& s) {
  for (const auto& p : phic)
    if (p.sample == s.sample) return p.phi_c;
  throw pipeline::InputError(in.manifest_name() + ": no find_phic artifact of the sample (compress " +
                             s.sample + ") of shear " + s.key + " in group 'phic'");
}

// The loop of one shear: sigma - sigma(0) against gamma over the last cycle.
void add_loop_rows(DataTable& t, const store::Artifact& a, const ShearInput& s) {
  const store::Table loop = store::get_table(a.content, "observables/loop");
  const auto& strain = loop.column("strain");
  const auto& ds = loop.column("stress_change");
  for (std::size_t k = 0; k < loop.rows(); ++k) t.add_row({strain[k], ds[k], s.gamma0, s.mu});
}

std::string mu_title(double mu) {
  return mu == 0.0 ? "μ = 0 (frictionless)" : "μ = " + legend_number(mu);
}

// fig1: G vs gamma0 at one phi, a series per mu (descending, the frictionless last).
std::vector<DataTable> fig1(const FigureInputs& in) {
  in.param("phi");
  const auto s = shears(in, "shear");
  DataTable t("G", {"gamma0", "G", "G_loss", "mu", "phi", "key"}, true);
  std::vector<double> mus;
  for (const auto& r : s) mus.push_back(r.mu);
  for (double mu : distinct(mus, true)) {
    t.add_series(mu_title(mu));
    const auto rows = rows_where(s, [&](const auto& r) { return same(r.mu, mu); },
                                 &ShearInput::gamma0);
    for (const auto& r : rows) t.add_row({r.gamma0, r.g, r.g_loss, r.mu, r.phi, r.key});
  }
  return {t};
}

// fig2: loops at one (phi, gamma0), a series per mu.
std::vector<DataTable> fig2(const FigureInputs& in) {
  in.param("phi");
  in.param("gamma0");
  const auto arts = in.group("shear", "shear");
  DataTable t("loop", {"strain", "stress_change", "gamma0", "mu"}, true);
  std::vector<ShearInput> s;
  for (const auto* a : arts) s.push_back(pipeline::shear_input(*a));
  std::vector<double> mus;
  for (const auto& r : s) mus.push_back(r.mu);
  for (double mu : distinct(mus, true)) {
    t.add_series(mu_title(mu));
    for (std::size_t k = 0; k < s.size(); ++k)
      if (same(s[k].mu, mu)) add_loop_rows(t, *arts[k], s[k]);
  }
  return {t};
}

DataTable phic_rows(const std::vector<PhicInput>& phic) {
  DataTable t("phic", {"phi_c", "Z0", "mu", "key"}, false);
  for (const auto& p : phic) t.add_row({p.phi_c, p.z0, p.mu, p.key});
  return t;
}

// fig3: G vs phi at one mu, a series per gamma0 (ascending), and phi_c.
std::vector<DataTable> fig3(const FigureInputs& in) {
  in.param("mu");
  const auto s = shears(in, "shear");
  const auto phic = phics(in, "phic", true);
  DataTable t("G", {"phi", "G", "G_loss", "gamma0", "mu", "key"}, true);
  std::vector<double> g0s;
  for (const auto& r : s) g0s.push_back(r.gamma0);
  for (double g0 : distinct(g0s, false)) {
    t.add_series("γ₀ = " + legend_number(g0));
    const auto rows = rows_where(s, [&](const auto& r) { return same(r.gamma0, g0); },
                                 &ShearInput::phi);
    for (const auto& r : rows) t.add_row({r.phi, r.g, r.g_loss, r.gamma0, r.mu, r.key});
  }
  return {t, phic_rows(phic)};
}

DataTable fit_row(const std::string& name, const store::FitResult& fit,
                  const std::vector<std::string>& with_errors,
                  const std::vector<std::string>& plain) {
  std::vector<std::string> cols;
  Row row;
  for (const auto& n : with_errors) {
    cols.push_back(n);
    cols.push_back(n + "_error");
    row.push_back(fit.at(n).value);
    row.push_back(fit.at(n).error);
  }
  for (const auto& n : plain) {
    cols.push_back(n);
    row.push_back(fit.at(n).value);
  }
  DataTable t(name, cols, false);
  t.add_row(row);
  return t;
}

// fig4: G/G_lin vs x, a series per (gamma0, mu), and the fitted parameters.
std::vector<DataTable> fig4(const FigureInputs& in) {
  const store::Artifact& a = single(in, "scaling", "fit_scaling");
  const store::Table p = store::get_table(a.content, "points");
  DataTable t("points", {"x", "G_over_G_lin", "used", "reason", "mu", "gamma0", "dphi", "phi", "sample"},
              true);
  std::vector<std::pair<double, double>> pairs;  // (gamma0, mu), first appearance order
  for (std::size_t k = 0; k < p.rows(); ++k) {
    const std::pair<double, double> key{p.column("gamma0")[k], p.column("mu")[k]};
    if (std::none_of(pairs.begin(), pairs.end(), [&](const auto& q) {
          return same(q.first, key.first) && same(q.second, key.second);
        }))
      pairs.push_back(key);
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [g0, mu] : pairs) {
    t.add_series(legend_number(g0) + ", " + legend_number(mu));  // the key title says (gamma0, mu)
    for (std::size_t k = 0; k < p.rows(); ++k)
      if (same(p.column("gamma0")[k], g0) && same(p.column("mu")[k], mu))
        t.add_row({p.column("x")[k], p.column("G_over_G_lin")[k], p.column("used")[k],
                   p.column("reason")[k], mu, g0, p.column("dphi")[k], p.column("phi")[k],
                   p.column("sample")[k]});
  }
  const store::FitResult fit = store::get_fit(a.content, "fit/scaling");
  return {t, fit_row("fit", fit, {"b1", "b2", "A0", "A1", "c"}, {"converged", "used", "points"})};
}

// The per_mu table of a fit_g0_dz artifact, with the columns asked for.
DataTable per_mu_rows(const std::string& name, const store::Artifact& a,
                      const std::vector<std::string>& cols) {
  const store::Table pm = store::get_table(a.content, "per_mu");
  DataTable t(name, cols, false);
  for (std::size_t k = 0; k < pm.rows(); ++k) {
    Row row;
    for (const auto& c : cols) row.push_back(pm.column(c)[k]);
    t.add_row(row);
  }
  return t;
}

// fig5: G0 vs mu (every row of per_mu; the script plots the converged ones).
std::vector<DataTable> fig5(const FigureInputs& in) {
  const store::Artifact& a = single(in, "g0", "fit_g0_dz");
  return {per_mu_rows("G0", a, {"mu", "G0", "G0_error", "converged", "states"})};
}

// S1, S2: G and G'' vs omega at one (mu, gamma0), a series per phi - phi_c (descending); and
// G_static of each series' state (the omega -> 0 limit) at the ends of its omega range.
std::vector<DataTable> s1_s2(const FigureInputs& in) {
  in.param("mu");
  in.param("gamma0");
  const auto s = shears(in, "shear");
  const auto phic = phics(in, "phic", true);
  const auto statics = linears(in, "linear");
  DataTable st("static", {"omega", "G_static", "G_stuck", "dphi", "phi", "key"}, true);
  std::vector<double> dphi_of;
  for (const auto& r : s) dphi_of.push_back(r.phi - own_phi_c(in, phic, r));
  // phi - phi_c carries the rounding of both; offsets that differ by < 1e-9 are one series.
  std::vector<double> levels;
  for (double d : dphi_of) {
    if (std::none_of(levels.begin(), levels.end(), [&](double l) { return std::fabs(l - d) < 1e-9; }))
      levels.push_back(d);
  }
  std::sort(levels.rbegin(), levels.rend());
  DataTable t("G", {"omega", "G", "G_loss", "dphi", "phi", "phi_c", "mu", "gamma0", "key"}, true);
  for (double level : levels) {
    t.add_series("φ − φc = " + legend_number(level));
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (std::fabs(dphi_of[k] - level) < 1e-9) rows.push_back(k);
    std::stable_sort(rows.begin(), rows.end(),
                     [&](std::size_t a, std::size_t b) { return s[a].omega < s[b].omega; });
    for (std::size_t k : rows)
      t.add_row({s[k].omega, s[k].g, s[k].g_loss, dphi_of[k], s[k].phi, s[k].phi - dphi_of[k],
                 s[k].mu, s[k].gamma0, s[k].key});
    st.add_series("G_static, φ − φc = " + legend_number(level));
    const pipeline::LinearInput* l = rows.empty() ? nullptr : linear_of(statics, s[rows[0]].sample);
    const pipeline::LinearState* state = l ? l->at(s[rows[0]].phi) : nullptr;
    if (state)
      for (std::size_t k : {rows.front(), rows.back()})
        st.add_row({s[k].omega, state->g, state->g_stuck, level, s[k].phi, l->key});
  }
  return {t, st};
}

// S3: loops at one (mu, phi), a series per gamma0 (descending), and the frictionless loop(s).
std::vector<DataTable> s3(const FigureInputs& in) {
  in.param("mu");
  in.param("phi");
  const auto arts = in.group("shear", "shear");
  const auto fl = in.group("frictionless", "shear", false);
  auto loops = [&](const std::string& name, const std::vector<const store::Artifact*>& g,
                   const std::string& prefix) {
    DataTable t(name, {"strain", "stress_change", "gamma0", "mu"}, true);
    std::vector<ShearInput> s;
    for (const auto* a : g) s.push_back(pipeline::shear_input(*a));
    std::vector<double> g0s;
    for (const auto& r : s) g0s.push_back(r.gamma0);
    for (double g0 : distinct(g0s, true)) {
      t.add_series(prefix + "γ₀ = " + legend_number(g0));
      for (std::size_t k = 0; k < s.size(); ++k)
        if (same(s[k].gamma0, g0)) add_loop_rows(t, *g[k], s[k]);
    }
    if (t.series().empty()) t.add_series(prefix + "none");
    return t;
  };
  return {loops("loop", arts, ""), loops("frictionless", fl, "μ = 0, ")};
}

// S4: G vs phi of two (or more) samples, in order of first appearance, with each phi_c; and
// G_static of every saved state of each sample over the phi range of its shears.
std::vector<DataTable> s4(const FigureInputs& in) {
  in.param("mu");
  in.param("gamma0");
  const auto s = shears(in, "shear");
  const auto phic = phics(in, "phic", true);
  const auto statics = linears(in, "linear");
  DataTable st("static", {"phi", "G_static", "G_stuck", "status", "sample", "key"}, true);
  std::vector<std::string> samples;
  for (const auto& r : s)
    if (std::find(samples.begin(), samples.end(), r.sample) == samples.end())
      samples.push_back(r.sample);
  DataTable t("G", {"phi", "G", "G_loss", "sample", "mu", "gamma0", "key"}, true);
  DataTable pc("phic", {"sample", "phi_c", "Z0", "key"}, false);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    t.add_series("sample " + std::to_string(i + 1));
    const auto rows = rows_where(s, [&](const auto& r) { return r.sample == samples[i]; },
                                 &ShearInput::phi);
    for (const auto& r : rows)
      t.add_row({r.phi, r.g, r.g_loss, static_cast<double>(i + 1), r.mu, r.gamma0, r.key});
    st.add_series("sample " + std::to_string(i + 1) + ", static");
    if (const pipeline::LinearInput* l = linear_of(statics, samples[i]); l && !rows.empty())
      for (const auto& state : l->states)
        if (state.phi >= rows.front().phi - 1e-9 && state.phi <= rows.back().phi + 1e-9)
          st.add_row({state.phi, state.g, state.g_stuck,
                      static_cast<double>(static_cast<int>(state.status)),
                      static_cast<double>(i + 1), l->key});
    const auto it = std::find_if(phic.begin(), phic.end(),
                                 [&](const auto& p) { return p.sample == samples[i]; });
    if (it == phic.end())
      pc.add_row({static_cast<double>(i + 1), kNaN, kNaN, std::string("none")});
    else
      pc.add_row({static_cast<double>(i + 1), it->phi_c, it->z0, it->key});
  }
  return {t, pc, st};
}

// S5, S7: a find_phic scalar per mu: mean over the samples, min, max, standard error; and
// every sample's value.
std::vector<DataTable> per_mu_summary(const FigureInputs& in, const std::string& name,
                                      const std::function<double(const PhicInput&)>& value) {
  const auto phic = phics(in, "phic", true);
  DataTable samples("samples", {"mu", name, "key"}, false);
  std::vector<double> mus;
  for (const auto& p : phic) {
    samples.add_row({p.mu, value(p), p.key});
    mus.push_back(p.mu);
  }
  DataTable t(name, {"mu", "mean", "min", "max", "std_error", "samples"}, false);
  for (double mu : distinct(mus, false)) {
    std::vector<double> v;
    for (const auto& p : phic)
      if (same(p.mu, mu)) v.push_back(value(p));
    const double n = static_cast<double>(v.size());
    double mean = 0.0;
    for (double x : v) mean += x / n;
    double ss = 0.0;
    for (double x : v) ss += (x - mean) * (x - mean);
    const double se = v.size() > 1 ? std::sqrt(ss / (n - 1.0) / n) : kNaN;
    t.add_row({mu, mean, *std::min_element(v.begin(), v.end()),
               *std::max_element(v.begin(), v.end()), se, n});
  }
  return {t, samples};
}

// S6: G0 vs Z0 - Z_iso, and the line through the origin.
std::vector<DataTable> s6(const FigureInputs& in) {
  const store::Artifact& a = single(in, "g0", "fit_g0_dz");
  const store::FitResult line = store::get_fit(a.content, "fit/line");
  return {per_mu_rows("G0", a, {"dZ", "G0", "G0_error", "mu", "in_line", "converged"}),
          fit_row("line", line, {"slope"}, {"r_squared", "n"})};
}

// S8: G_lin - G0 vs phi - phi_c, a series per listed mu; the exponent a per mu (inset).
std::vector<DataTable> s8(const FigureInputs& in) {
  const store::Artifact& a = single(in, "g0", "fit_g0_dz");
  const std::vector<double> mus = in.manifest().param_list("mu");
  if (mus.empty())
    throw pipeline::InputError(in.manifest_name() + ": product S8 needs the param list 'mu'");
  const store::Table pm = store::get_table(a.content, "per_mu");
  const store::Table gl = store::get_table(a.content, "g_lin");
  DataTable t("dG", {"dphi", "dG", "G_lin", "G0", "used", "mu", "phi", "sample"}, true);
  for (double mu : mus) {
    t.add_series(mu_title(mu));
    double g0 = kNaN;
    for (std::size_t k = 0; k < pm.rows(); ++k)
      if (same(pm.column("mu")[k], mu) && pm.column("converged")[k] == 1.0) g0 = pm.column("G0")[k];
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < gl.rows(); ++k)
      if (same(gl.column("mu")[k], mu)) rows.push_back(k);
    std::stable_sort(rows.begin(), rows.end(), [&](std::size_t x, std::size_t y) {
      return gl.column("dphi")[x] < gl.column("dphi")[y];
    });
    for (std::size_t k : rows) {
      const double g_lin = gl.column("G_lin")[k];
      t.add_row({gl.column("dphi")[k], g_lin - g0, g_lin, g0, gl.column("used")[k], mu,
                 gl.column("phi")[k], gl.column("sample")[k]});
    }
  }
  return {t, per_mu_rows("a", a, {"mu", "a", "a_error", "converged"})};
}

using Maker = std::function<std::vector<DataTable>(const FigureInputs&)>;

const std::map<std::string, Maker>& makers() {
  static const std::map<std::string, Maker> m = {
      {"fig1", fig1},
      {"fig2", fig2},
      {"fig3", fig3},
      {"fig4", fig4},
      {"fig5", fig5},
      {"S1", s1_s2},
      {"S2", s1_s2},
      {"S3", s3},
      {"S4", s4},
      {"S5", [](const FigureInputs& in) {
         return per_mu_summary(in, "phi_c", [](const PhicInput& p) { return p.phi_c; });
       }},
      {"S6", s6},
      {"S7", [](const FigureInputs& in) {
         return per_mu_summary(in, "Z0", [](const PhicInput& p) { return p.z0; });
       }},
      {"S8", s8},
      {"finite_size", finite_size_tables},
  };
  return m;
}

}  // namespace

const std::vector<std::string>& known_products() {
  static const std::vector<std::string> names = {"fig1", "fig2", "fig3", "fig4", "fig5",
                                                 "S1",   "S2",   "S3",   "S4",   "S5",
                                                 "S6",   "S7",   "S8",   "finite_size"};
  return names;
}

std::vector<DataTable> figure_tables(const FigureInputs& in) {
  const std::string& product = in.manifest().product;
  const auto it = makers().find(product);
  if (it == makers().end())
    throw pipeline::InputError(in.manifest_name() + ": unknown product '" + product +
                               "' (render knows fig1..fig5, S1..S8, finite_size)");
  return it->second(in);
}

std::string legend_number(double v) {
  if (v == 0.0) return "0";
  if (!std::isfinite(v)) return "NaN";
  char buf[48];
  const double a = std::fabs(v);
  if (a >= 0.1 && a < 1e4) {
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
  }
  int e = static_cast<int>(std::floor(std::log10(a)));
  double m = v / std::pow(10.0, e);
  if (std::fabs(m) >= 9.995) {  // 9.9999 prints as 10: carry into the exponent
    m /= 10.0;
    ++e;
  }
  std::snprintf(buf, sizeof buf, "%.3ge%d", m, e);
  return buf;
}

}  // namespace fj::figures
