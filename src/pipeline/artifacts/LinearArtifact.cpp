#include "pipeline/artifacts/LinearArtifact.h"

#include <cmath>

#include "pipeline/cli/InputError.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const std::vector<std::string> kColumns = {
    "state", "phi", "z", "z_raw", "pressure", "G", "G_affine", "G_nonaffine", "status", "solver",
    "residual", "floppy_modes", "self_stresses", "shear_residual", "G_stuck", "status_stuck",
    "solver_stuck", "residual_stuck", "floppy_modes_stuck", "disks", "rattlers", "contacts",
    "stuck", "sliding", "restuck", "unjammed_by_rule"};

// G's in k_n (a 2D modulus); residuals relative; codes and counts pure numbers.
store::Units units_of_states() {
  store::Units u;
  for (const std::string& c : kColumns) u[c] = "1";
  for (const char* c : {"pressure", "G", "G_affine", "G_nonaffine", "G_stuck"}) u[c] = "k_n";
  return u;
}

double code(linear::ResponseStatus s) { return static_cast<double>(static_cast<int>(s)); }
double code(linear::Solver s) { return static_cast<double>(static_cast<int>(s)); }
double count(std::size_t n) { return static_cast<double>(n); }

}  // namespace

void put_linear(store::Content& content, double mu, const std::vector<LinearRow>& rows) {
  store::Table t(kColumns);
  std::size_t rigid = 0, unjammed = 0, flowing = 0;
  for (const LinearRow& row : rows) {
    const linear::StaticResult& r = row.result;
    const linear::ShearResponse &a = r.response, &b = r.all_stuck;
    t.add_row({count(row.state), row.phi, row.z, row.z_raw, row.pressure, a.g, a.g_affine,
               a.g_nonaffine, code(a.status), code(a.solver), a.residual,
               count(a.floppy.floppy_modes), count(a.floppy.self_stresses), a.floppy.shear_residual,
               b.g, code(b.status), code(b.solver), b.residual, count(b.floppy.floppy_modes),
               count(r.disks), count(r.rattlers), count(r.contacts), count(r.stuck),
               count(r.sliding), count(r.restuck), row.unjammed_by_rule ? 1.0 : 0.0});
    rigid += a.status == linear::ResponseStatus::kRigid ? 1 : 0;
    unjammed += a.status == linear::ResponseStatus::kUnjammed ? 1 : 0;
    flowing += a.status == linear::ResponseStatus::kFlowing ? 1 : 0;
  }
  store::put_table(content, "linear/states", t, units_of_states());
  content.set_attribute("linear/states", "status_codes",
                        std::vector<std::string>{"0 rigid", "1 unjammed", "2 failed", "3 flowing"});
  content.set_attribute("linear/states", "solver_codes",
                        std::vector<std::string>{"0 none", "1 BiCGSTAB", "2 sparse LU",
                                                 "3 least-squares QR"});
  store::FitResult summary;
  const double nan = std::nan("");
  summary.add("mu", mu, nan);
  summary.add("states", count(rows.size()), nan);
  summary.add("rigid", count(rigid), nan);
  summary.add("unjammed", count(unjammed), nan);
  summary.add("flowing", count(flowing), nan);
  store::put_fit(content, "results/summary", summary,
                 {{"mu", "1"}, {"states", "1"}, {"rigid", "1"}, {"unjammed", "1"}, {"flowing", "1"}});
  set_layout(content, kLinearLayout);
}

const LinearState* LinearInput::at(double phi) const {
  for (const LinearState& s : states)
    if (std::fabs(s.phi - phi) <= 1e-9) return &s;
  return nullptr;
}

LinearInput linear_input(const store::Artifact& a) {
  if (a.provenance.stage != "linear" || a.provenance.input_keys.size() != 1)
    throw InputError(a.file.string() + " is not a linear artifact");
  require_layout(a, kLinearLayout);
  LinearInput in;
  in.key = a.provenance.key;
  in.sample = a.provenance.input_keys[0];
  in.mu = store::get_fit(a.content, "results/summary").at("mu").value;
  const store::Table t = store::get_table(a.content, "linear/states");
  const auto &phi = t.column("phi"), &g = t.column("G"), &g_stuck = t.column("G_stuck"),
             &status = t.column("status"), &floppy = t.column("floppy_modes"),
             &sliding = t.column("sliding"), &z = t.column("z"),
             &unjammed = t.column("unjammed_by_rule");
  for (std::size_t k = 0; k < t.rows(); ++k)
    in.states.push_back({phi[k], g[k], g_stuck[k],
                         static_cast<linear::ResponseStatus>(static_cast<int>(status[k])),
                         floppy[k], sliding[k], z[k], unjammed[k] != 0.0});
  return in;
}

}  // namespace fj::pipeline
