#pragma once
// The fit_g0_dz artifact (SPEC §4, paper Eq. 8 and Fig S6): per mu the fit G_lin = G0 + A
// (phi - phi_c)^a, then G0 = c + s (Z0 - Z_iso); its one writer and its one
// reader (docs/store.md, "Layouts"; docs/fit-stages.md).
//
//   per_mu    table, one row per mu (ascending): mu, states, samples, phi_c (mean), Z0, Z0_raw,
//             Z_iso, dZ, G0, G0_error, A, A_error, a, a_error, chi2, dof, converged, in_line,
//             Z0_error (standard error over samples, NaN with one), G0_error_phi_c,
//             a_error_phi_c (phi_c's part of G0_error, a_error alone), weighted (1 when the fit
//             was weighted by the G_lin errors); errors of G0, A, a include phi_c's
//   fit/line  fit scalars, in this order: slope, intercept (with their errors), r_squared
//             (uncentred), r_squared_centered, rss (the line's chi2: weighted when G0's
//             errors are all known), n, dof (errors NaN); attribute model. The line
//             G0 = intercept + slope (Z0 - Z_iso) over the converged mu > 0 is the one that
//             Fig S6 draws and the report judges.
//   g_lin     the states' G_lin (GLinTable.h), with the column used
//   inputs    shear keys sorted, find_phic keys sorted, linear keys sorted

#include <string>
#include <vector>

#include "analysis/LineFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

// 2: fit/line has an intercept (layout 1: through the origin, read as intercept 0 ± 0).
inline constexpr Layout kG0Layout{"fit_g0_dz", 2, 1};

struct G0MuRow {
  double mu = 0, states = 0, samples = 0, phi_c = 0, z0 = 0, z0_raw = 0, z_iso = 0, dz = 0,
         g0 = 0, g0_error = 0, amplitude = 0, amplitude_error = 0, a = 0, a_error = 0, chi2 = 0,
         dof = 0, converged = 0, in_line = 0, z0_error = 0, g0_error_phi_c = 0,
         a_error_phi_c = 0, weighted = 0;
};

// per_mu from `rows`, fit/line from `line`, g_lin from `sweeps` with `used` (one per sweep).
void put_g0(store::Content& content, const std::vector<G0MuRow>& rows,
            const analysis::LineFit& line, const FitInputs& inputs,
            const std::vector<Sweep>& sweeps, const std::vector<double>& used);

struct G0Output {
  std::string key;
  std::string g_lin_method;  // the recorded fit.g_lin_method, "extrapolated" when not recorded
  std::vector<G0MuRow> per_mu;
  analysis::LineFit line;  // n as stored
};

// InputError when `a` is not a fit_g0_dz artifact. Z0_error, G0_error_phi_c, a_error_phi_c and
// weighted are NaN in an artifact written before they were.
G0Output g0_output(const store::Artifact& a);

}  // namespace fj::pipeline
