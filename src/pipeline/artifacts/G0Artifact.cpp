#include "pipeline/artifacts/G0Artifact.h"

#include <algorithm>
#include <cmath>

#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/cli/InputError.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const char* const kPerMu = "per_mu";
const char* const kLine = "fit/line";

// G0, A and their errors in k_n (G_lin = G0 + A dphi^a); everything else a pure number.
store::Units per_mu_units(const std::vector<std::string>& columns) {
  store::Units u;
  for (const std::string& c : columns) u[c] = "1";
  for (const char* c : {"G0", "G0_error", "A", "A_error", "G0_error_phi_c"}) u[c] = "k_n";
  return u;
}

}  // namespace

void put_g0(store::Content& out, const std::vector<G0MuRow>& rows,
            const analysis::LineFit& line, const FitInputs& inputs,
            const std::vector<Sweep>& sweeps, const std::vector<double>& used) {
  store::Table per_mu({"mu", "states", "samples", "phi_c", "Z0", "Z0_raw", "Z_iso", "dZ", "G0",
                       "G0_error", "A", "A_error", "a", "a_error", "chi2", "dof", "converged",
                       "in_line", "Z0_error", "G0_error_phi_c", "a_error_phi_c", "weighted"});
  for (const G0MuRow& r : rows)
    per_mu.add_row({r.mu, r.states, r.samples, r.phi_c, r.z0, r.z0_raw, r.z_iso, r.dz, r.g0,
                    r.g0_error, r.amplitude, r.amplitude_error, r.a, r.a_error, r.chi2, r.dof,
                    r.converged, r.in_line, r.z0_error, r.g0_error_phi_c, r.a_error_phi_c,
                    r.weighted});
  store::put_table(out, kPerMu, per_mu, per_mu_units(per_mu.names()));
  store::FitResult f;
  f.add("slope", line.slope, line.slope_error);
  f.add("intercept", line.intercept, line.intercept_error);
  f.add("r_squared", line.r_squared, NAN);
  f.add("r_squared_centered", line.r_squared_centered, NAN);
  f.add("rss", line.chi2, NAN);
  f.add("n", static_cast<double>(line.n), NAN);
  f.add("dof", static_cast<double>(line.dof), NAN);
  // chi2 ("rss") is weighted by the G0 errors when the line was (per_mu/weighted), so a number.
  store::put_fit(out, kLine, f,
                 {{"slope", "k_n"}, {"intercept", "k_n"}, {"r_squared", "1"},
                  {"r_squared_centered", "1"}, {"rss", "1"}, {"n", "1"}, {"dof", "1"}});
  out.set_attribute(kLine, "model",
                    std::string("G0 = intercept + slope (Z0 - Z_iso), mu > 0, weighted by G0's "
                                "errors when all are known"));
  put_g_lin(out, inputs, sweeps, used);
  set_layout(out, kG0Layout);
}

G0Output g0_output(const store::Artifact& a) {
  if (a.provenance.stage != "fit_g0_dz")
    throw InputError(a.file.string() + " is not a fit_g0_dz artifact but a " + a.provenance.stage +
                     " artifact");
  const int version = require_layout(a, kG0Layout);
  G0Output out;
  out.key = a.provenance.key;
  out.g_lin_method = recorded_text(a, "fit.g_lin_method").value_or("extrapolated");
  const store::Table t = store::get_table(a.content, kPerMu);
  auto col = [&](const char* name, std::size_t k) { return t.column(name)[k]; };
  auto later = [&](const char* name, std::size_t k) {  // a column added later: NaN when absent
    const auto& names = t.names();
    return std::find(names.begin(), names.end(), name) != names.end() ? t.column(name)[k] : NAN;
  };
  for (std::size_t k = 0; k < t.rows(); ++k)
    out.per_mu.push_back({col("mu", k), col("states", k), col("samples", k), col("phi_c", k),
                          col("Z0", k), col("Z0_raw", k), col("Z_iso", k), col("dZ", k),
                          col("G0", k), col("G0_error", k), col("A", k), col("A_error", k),
                          col("a", k), col("a_error", k), col("chi2", k), col("dof", k),
                          col("converged", k), col("in_line", k), later("Z0_error", k),
                          later("G0_error_phi_c", k), later("a_error_phi_c", k),
                          later("weighted", k)});
  const store::FitResult f = store::get_fit(a.content, kLine);
  out.line.slope = f.at("slope").value;
  out.line.slope_error = f.at("slope").error;
  out.line.r_squared = f.at("r_squared").value;
  out.line.r_squared_centered = f.at("r_squared_centered").value;
  out.line.chi2 = f.at("rss").value;
  out.line.n = static_cast<std::size_t>(f.at("n").value);
  if (version >= 2) {
    out.line.intercept = f.at("intercept").value;
    out.line.intercept_error = f.at("intercept").error;
    out.line.dof = static_cast<std::size_t>(f.at("dof").value);
  } else {  // through the origin
    out.line.intercept = out.line.intercept_error = 0.0;
    out.line.dof = out.line.n >= 1 ? out.line.n - 1 : 0;
  }
  return out;
}

}  // namespace fj::pipeline
