#include "figures/FigureTables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

#include "figures/FiniteSizeTable.h"
#include "pipeline/G0Artifact.h"
#include "pipeline/GLinTable.h"
#include "pipeline/LinearArtifact.h"
#include "pipeline/PhicArtifact.h"
#include "pipeline/SamplePhiC.h"
#include "pipeline/ScalingArtifact.h"
#include "pipeline/ShearArtifact.h"
#include "pipeline/InputError.h"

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

// The phi_c of a shear's sample (pipeline::phi_c_of: its own find_phic, else the mean at its mu,
// said on stderr); InputError naming the shear when no find_phic of its mu is in group 'phic'.
double phi_c_of_shear(const FigureInputs& in, const std::vector<PhicInput>& phic,
                      const ShearInput& s) {
  const pipeline::SamplePhiC p = pipeline::phi_c_of(s.sample, s.mu, phic);
  if (!p.found())
    throw pipeline::InputError(in.manifest_name() + ": no find_phic artifact of the sample " +
                               "(compress " + s.sample + ") of shear " + s.key +
                               ", nor of its mu, in group 'phic'");
  if (!p.own)
    std::fprintf(stderr,
                 "%s: no find_phic of the sample (compress %s) of shear %s: phi_c is the mean "
                 "over the %zu find_phic artifacts of mu = %s\n",
                 in.manifest_name().c_str(), s.sample.c_str(), s.key.c_str(), p.samples,
                 legend_number(s.mu).c_str());
  return p.value;
}

// The loop of one shear: sigma - sigma(0) against gamma over the last cycle.
void add_loop_rows(DataTable& t, const store::Artifact& a, const ShearInput& s) {
  const pipeline::ShearLoop loop = pipeline::shear_loop(a);
  for (std::size_t k = 0; k < loop.strain.size(); ++k)
    t.add_row({loop.strain[k], loop.stress_change[k], s.gamma0, s.mu});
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

// One row of named values.
DataTable one_row(const std::string& name, const std::vector<std::pair<std::string, double>>& v) {
  std::vector<std::string> cols;
  Row row;
  for (const auto& [n, x] : v) {
    cols.push_back(n);
    row.push_back(x);
  }
  DataTable t(name, cols, false);
  t.add_row(row);
  return t;
}

// fig4: G/G_lin vs x, a series per (gamma0, mu), and the fitted parameters.
std::vector<DataTable> fig4(const FigureInputs& in) {
  const pipeline::ScalingOutput f = pipeline::scaling_output(single(in, "scaling", "fit_scaling"));
  DataTable t("points", {"x", "G_over_G_lin", "used", "reason", "mu", "gamma0", "dphi", "phi", "sample"},
              true);
  std::vector<std::pair<double, double>> pairs;  // (gamma0, mu), first appearance order
  for (const auto& p : f.rows) {
    const std::pair<double, double> key{p.gamma0, p.mu};
    if (std::none_of(pairs.begin(), pairs.end(), [&](const auto& q) {
          return same(q.first, key.first) && same(q.second, key.second);
        }))
      pairs.push_back(key);
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [g0, mu] : pairs) {
    t.add_series(legend_number(g0) + ", " + legend_number(mu));  // the key title says (gamma0, mu)
    for (const auto& p : f.rows)
      if (same(p.gamma0, g0) && same(p.mu, mu))
        t.add_row({p.x, p.g_over_g_lin, p.used, static_cast<double>(static_cast<int>(p.reason)), mu,
                   g0, p.dphi, p.phi, p.sample});
  }
  return {t, one_row("fit", {{"b1", f.b1.value}, {"b1_error", f.b1.error},
                             {"b2", f.b2.value}, {"b2_error", f.b2.error},
                             {"A0", f.a0.value}, {"A0_error", f.a0.error},
                             {"A1", f.a1.value}, {"A1_error", f.a1.error},
                             {"c", f.c.value},   {"c_error", f.c.error},
                             {"converged", f.converged ? 1.0 : 0.0},
                             {"used", f.used},   {"points", f.points}})};
}

// The per_mu rows of a fit_g0_dz artifact, with the columns `row` gives.
DataTable per_mu_rows(const std::string& name, const pipeline::G0Output& g,
                      const std::vector<std::string>& cols,
                      const std::function<Row(const pipeline::G0MuRow&)>& row) {
  DataTable t(name, cols, false);
  for (const auto& r : g.per_mu) t.add_row(row(r));
  return t;
}

// fig5: G0 vs mu (every row of per_mu; the script plots the converged ones).
std::vector<DataTable> fig5(const FigureInputs& in) {
  const pipeline::G0Output g = pipeline::g0_output(single(in, "g0", "fit_g0_dz"));
  return {per_mu_rows("G0", g, {"mu", "G0", "G0_error", "converged", "states"},
                      [](const auto& r) -> Row { return {r.mu, r.g0, r.g0_error, r.converged, r.states}; })};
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
  for (const auto& r : s) dphi_of.push_back(r.phi - phi_c_of_shear(in, phic, r));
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
  const pipeline::G0Output g = pipeline::g0_output(single(in, "g0", "fit_g0_dz"));
  return {per_mu_rows("G0", g, {"dZ", "G0", "G0_error", "mu", "in_line", "converged"},
                      [](const auto& r) -> Row {
                        return {r.dz, r.g0, r.g0_error, r.mu, r.in_line, r.converged};
                      }),
          one_row("line", {{"slope", g.line.slope},
                           {"slope_error", g.line.slope_error},
                           {"r_squared", g.line.r_squared},
                           {"n", static_cast<double>(g.line.n)}})};
}

// S8: G_lin - G0 vs phi - phi_c, a series per listed mu; the exponent a per mu (inset).
std::vector<DataTable> s8(const FigureInputs& in) {
  const store::Artifact& a = single(in, "g0", "fit_g0_dz");
  const std::vector<double> mus = in.manifest().param_list("mu");
  if (mus.empty())
    throw pipeline::InputError(in.manifest_name() + ": product S8 needs the param list 'mu'");
  const pipeline::G0Output g = pipeline::g0_output(a);
  const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
  DataTable t("dG", {"dphi", "dG", "G_lin", "G0", "used", "mu", "phi", "sample"}, true);
  for (double mu : mus) {
    t.add_series(mu_title(mu));
    double g0 = kNaN;
    for (const auto& r : g.per_mu)
      if (same(r.mu, mu) && r.converged == 1.0) g0 = r.g0;
    std::vector<const pipeline::GLinRow*> rows;
    for (const auto& r : gl.rows)
      if (same(r.mu, mu)) rows.push_back(&r);
    std::stable_sort(rows.begin(), rows.end(),
                     [](const auto* x, const auto* y) { return x->dphi < y->dphi; });
    for (const auto* r : rows)
      t.add_row({r->dphi, r->g_lin - g0, r->g_lin, g0, r->used, mu, r->phi, r->sample});
  }
  return {t, per_mu_rows("a", g, {"mu", "a", "a_error", "converged"}, [](const auto& r) -> Row {
            return {r.mu, r.a, r.a_error, r.converged};
          })};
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
