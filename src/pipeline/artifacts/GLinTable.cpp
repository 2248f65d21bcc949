#include "pipeline/artifacts/GLinTable.h"

#include <cmath>

#include "store/Table.h"

namespace fj::pipeline {

namespace {

const char* const kGLin = "g_lin";

void put(store::Content& content, const FitInputs& inputs, const std::vector<Sweep>& sweeps,
         const std::vector<double>* used) {
  store::Table t({"sample", "mu", "phi", "phi_c", "phi_c_own", "phi_c_samples", "dphi",
                  "amplitudes", "G_lin", "G_lin_error", "slope", "plateau", "n_used",
                  "relative_drop", "static"});
  for (const Sweep& w : sweeps) {
    const bool g = w.has_g_lin;
    t.add_row(
        {static_cast<double>(inputs.sample_index(w.sample)), w.mu, w.phi,
         w.has_phi_c ? w.phi_c : NAN, w.phi_c_own ? 1.0 : 0.0, static_cast<double>(w.phi_c_samples),
         w.has_phi_c ? w.dphi() : NAN, static_cast<double>(w.shears.size()),
         g ? w.g_lin.g_lin : NAN, g ? w.g_lin.uncertainty : NAN, g ? w.g_lin.slope : NAN,
         g ? (w.g_lin.method == analysis::LinearLimitMethod::kPlateauMean ? 1.0 : 0.0) : NAN,
         g ? static_cast<double>(w.g_lin.used.size()) : 0.0, g ? w.g_lin.relative_drop : NAN,
         g && w.g_lin.method == analysis::LinearLimitMethod::kStatic ? 1.0 : 0.0});
  }
  if (used) t.add_column("used", *used);
  store::Units units;
  for (const std::string& c : t.names()) units[c] = "1";
  for (const char* c : {"G_lin", "G_lin_error", "slope"}) units[c] = "k_n";  // slope: dG/dgamma0
  store::put_table(content, kGLin, t, units);
  content.set_attribute(kGLin, "samples", inputs.samples);
}

}  // namespace

void put_g_lin(store::Content& content, const FitInputs& inputs, const std::vector<Sweep>& sweeps) {
  put(content, inputs, sweeps, nullptr);
}

void put_g_lin(store::Content& content, const FitInputs& inputs, const std::vector<Sweep>& sweeps,
               const std::vector<double>& used) {
  put(content, inputs, sweeps, &used);
}

GLinTable g_lin_table_of(const store::Artifact& a) {
  const store::Table t = store::get_table(a.content, kGLin);
  bool has_used = false;
  for (const std::string& n : t.names()) has_used = has_used || n == "used";
  GLinTable out;
  auto col = [&](const char* name, std::size_t k) { return t.column(name)[k]; };
  for (std::size_t k = 0; k < t.rows(); ++k)
    out.rows.push_back({col("sample", k), col("mu", k), col("phi", k), col("phi_c", k),
                        col("phi_c_own", k), col("phi_c_samples", k), col("dphi", k),
                        col("amplitudes", k), col("G_lin", k), col("G_lin_error", k),
                        col("slope", k), col("plateau", k), col("n_used", k),
                        col("relative_drop", k), col("static", k),
                        has_used ? col("used", k) : std::nan("")});
  if (const auto* s = a.content.attribute(kGLin, "samples"))
    if (const auto* v = std::get_if<std::vector<std::string>>(s)) out.samples = *v;
  return out;
}

}  // namespace fj::pipeline
