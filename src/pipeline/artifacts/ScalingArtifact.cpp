#include "pipeline/artifacts/ScalingArtifact.h"

#include <cmath>
#include <variant>

#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/cli/InputError.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const char* const kScaling = "fit/scaling";
const char* const kCovariance = "fit/covariance";
const char* const kPoints = "points";

const std::vector<std::string> kReasonNames = {"0 used", "1 second plateau (G at the mu = 0 value)",
                                               "2 no G_lin (too few amplitudes >= fit.gamma0_min)",
                                               "3 phi <= phi_c", "4 G <= 0 or G_lin <= 0"};

double count(std::size_t n) { return static_cast<double>(n); }

// Exponents, amplitudes of G/G_lin, counts: pure numbers; the G's of the points in k_n.
store::Units units_of(const store::FitResult& f) {
  store::Units u;
  for (const store::FitValue& v : f.values) u[v.name] = "1";
  return u;
}
const store::Units kPointUnits = {
    {"sample", "1"}, {"mu", "1"},         {"phi", "1"},  {"phi_c", "1"},
    {"dphi", "1"},   {"gamma0", "1"},     {"G", "k_n"},  {"G_lin", "k_n"},
    {"x", "1"},      {"G_over_G_lin", "1"}, {"F", "1"},  {"G_frictionless", "k_n"},
    {"used", "1"},   {"reason", "1"}};

}  // namespace

void put_scaling(store::Content& out, const analysis::ScalingFitResult& fit,
                 const analysis::ScalingParams& phi_c_errors, std::size_t phi_c_averaged_mu, const std::vector<ScalingRow>& rows,
                 const FitInputs& inputs, const std::vector<Sweep>& sweeps) {
  store::FitResult r;
  r.add("b1", fit.params.b1, fit.std_errors.b1);
  r.add("b2", fit.params.b2, fit.std_errors.b2);
  r.add("A0", fit.params.a0, fit.std_errors.a0);
  r.add("A1", fit.params.a1, fit.std_errors.a1);
  r.add("c", fit.params.a1, fit.std_errors.a1);
  r.add("b1_phi_c", phi_c_errors.b1, NAN);
  r.add("b2_phi_c", phi_c_errors.b2, NAN);
  r.add("A0_phi_c", phi_c_errors.a0, NAN);
  r.add("A1_phi_c", phi_c_errors.a1, NAN);
  r.add("chi2", fit.chi2, NAN);
  r.add("dof", count(fit.dof), NAN);
  r.add("reduced_chi2", fit.reduced_chi2, NAN);
  r.add("iterations", count(fit.iterations), NAN);
  r.add("converged", fit.converged ? 1.0 : 0.0, NAN);
  r.add("points", count(rows.size()), NAN);
  r.add("used", count(fit.used.size()), NAN);
  r.add("second_plateau", count(fit.excluded.size()), NAN);
  r.add("phi_c_averaged_mu", count(phi_c_averaged_mu), NAN);
  store::put_fit(out, kScaling, r, units_of(r));
  out.set_attribute(kScaling, "message", fit.message);
  out.set_attribute(kScaling, "residual", std::string("log: ln(G/G_lin) - ln F(x)"));
  out.put(kCovariance, std::vector<double>(fit.covariance), {4, 4});
  out.set_attribute(kCovariance, "order", std::vector<std::string>{"b1", "b2", "A0", "A1"});
  out.set_unit(kCovariance, "1");

  store::Table t({"sample", "mu", "phi", "phi_c", "dphi", "gamma0", "G", "G_lin", "x",
                  "G_over_G_lin", "F", "G_frictionless", "used", "reason"});
  for (const ScalingRow& p : rows)
    t.add_row({p.sample, p.mu, p.phi, p.phi_c, p.dphi, p.gamma0, p.g, p.g_lin, p.x,
               p.g_over_g_lin, p.f, p.g_frictionless, p.used,
               static_cast<double>(static_cast<int>(p.reason))});
  store::put_table(out, kPoints, t, kPointUnits);
  out.set_attribute(kPoints, "reason_codes", kReasonNames);
  out.set_attribute(kPoints, "samples", inputs.samples);
  put_g_lin(out, inputs, sweeps);
  set_layout(out, kScalingLayout);
}

ScalingOutput scaling_output(const store::Artifact& a) {
  if (a.provenance.stage != "fit_scaling")
    throw InputError(a.file.string() + " is not a fit_scaling artifact but a " +
                     a.provenance.stage + " artifact");
  require_layout(a, kScalingLayout);
  const store::FitResult f = store::get_fit(a.content, kScaling);
  auto estimate = [&](const char* name) { return Estimate{f.at(name).value, f.at(name).error}; };
  auto value = [&](const char* name) { return f.at(name).value; };
  ScalingOutput s;
  s.key = a.provenance.key;
  s.b1 = estimate("b1");
  s.b2 = estimate("b2");
  s.a0 = estimate("A0");
  s.a1 = estimate("A1");
  s.c = estimate("c");
  // Written since phi_c's error is propagated: NaN in an older artifact.
  auto later = [&](const char* name) {
    for (const store::FitValue& v : f.values)
      if (v.name == name) return v.value;
    return std::nan("");
  };
  s.phi_c_errors = {later("b1_phi_c"), later("b2_phi_c"), later("A0_phi_c"), later("A1_phi_c")};
  s.chi2 = value("chi2");
  s.dof = value("dof");
  s.reduced_chi2 = value("reduced_chi2");
  s.iterations = value("iterations");
  s.converged = value("converged") == 1.0;
  s.points = value("points");
  s.used = value("used");
  s.second_plateau = value("second_plateau");
  s.phi_c_averaged_mu = value("phi_c_averaged_mu");
  if (const auto* m = a.content.attribute(kScaling, "message"))
    if (const auto* text = std::get_if<std::string>(m)) s.message = *text;
  s.covariance = a.content.get<double>(kCovariance);
  const store::Table t = store::get_table(a.content, kPoints);
  if (const auto* v = a.content.attribute(kPoints, "samples"))
    if (const auto* keys = std::get_if<std::vector<std::string>>(v)) s.samples = *keys;
  auto col = [&](const char* name, std::size_t k) { return t.column(name)[k]; };
  for (std::size_t k = 0; k < t.rows(); ++k)
    s.rows.push_back({col("sample", k), col("mu", k), col("phi", k), col("phi_c", k),
                      col("dphi", k), col("gamma0", k), col("G", k), col("G_lin", k), col("x", k),
                      col("G_over_G_lin", k), col("F", k), col("G_frictionless", k),
                      col("used", k),
                      static_cast<ScalingReason>(static_cast<int>(col("reason", k)))});
  return s;
}

}  // namespace fj::pipeline
