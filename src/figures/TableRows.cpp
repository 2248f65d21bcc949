#include "figures/TableRows.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/cli/InputError.h"
#include "pipeline/artifacts/SamplePhiC.h"

namespace fj::figures {

using pipeline::PhicInput;
using pipeline::ShearInput;

std::vector<ShearInput> shears(const FigureInputs& in, const std::string& group) {
  std::vector<ShearInput> out;
  for (const store::Artifact* a : in.group(group, "shear")) out.push_back(pipeline::shear_input(*a));
  return out;
}

std::vector<std::vector<double>> shear_cycles(const FigureInputs& in, const std::string& group) {
  std::vector<std::vector<double>> out;
  for (const store::Artifact* a : in.group(group, "shear"))
    out.push_back(pipeline::shear_cycle_g_or_none(*a));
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

const store::Artifact& single(const FigureInputs& in, const std::string& group,
                              const std::string& stage) {
  const auto g = in.group(group, stage);
  if (g.size() != 1)
    throw pipeline::InputError(in.manifest_name() + ": group '" + group + "' must hold one " +
                               stage + " artifact, not " + std::to_string(g.size()));
  return *g.front();
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

std::vector<double> distinct(std::vector<double> v, bool descending) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || !same(out.back(), x)) out.push_back(x);
  if (descending) std::reverse(out.begin(), out.end());
  return out;
}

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

void add_loop_rows(DataTable& t, const store::Artifact& a, const ShearInput& s) {
  const pipeline::ShearLoop loop = pipeline::shear_loop(a);
  for (std::size_t k = 0; k < loop.strain.size(); ++k)
    t.add_row({loop.strain[k], loop.stress_change[k], s.gamma0, s.mu});
}

DataTable phic_rows(const std::vector<PhicInput>& phic) {
  DataTable t("phic", {"phi_c", "Z0", "mu", "key"}, false);
  for (const auto& p : phic) t.add_row({p.phi_c, p.z0, p.mu, p.key});
  return t;
}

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

DataTable per_mu_rows(const std::string& name, const pipeline::G0Output& g,
                      const std::vector<std::string>& cols,
                      const std::function<Row(const pipeline::G0MuRow&)>& row) {
  DataTable t(name, cols, false);
  for (const auto& r : g.per_mu) t.add_row(row(r));
  return t;
}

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

std::string mu_title(double mu) {
  return mu == 0.0 ? "μ = 0 (frictionless)" : "μ = " + key_number(mu);
}

std::string key_number(double v) {
  const std::string plain = legend_number(v);  // "3e-6": mantissa, then the exponent
  const auto e = plain.find('e');
  if (e == std::string::npos) return plain;
  const std::string mantissa = plain.substr(0, e), power = "10^{" + plain.substr(e + 1) + "}";
  if (mantissa == "1") return power;
  if (mantissa == "-1") return "-" + power;
  return mantissa + "×" + power;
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
