#pragma once
// The table g_lin that both fit artifacts (fit_scaling, fit_g0_dz) hold: one row per state (a
// sweep of FitInputs.h), its phi_c and its G_lin; its one writer and its one reader
// (docs/store.md, "Layouts").
//
//   g_lin   table, one row per sweep in the order of make_sweeps (mu, sample, phi):
//           sample, mu, phi, phi_c, phi_c_own, phi_c_samples, dphi, amplitudes, G_lin,
//           G_lin_error, slope, plateau, n_used, relative_drop, static
//           and, in fit_g0_dz only, used (1 when the state is in its mu's G0 fit);
//           attribute samples: the sorted compress keys that `sample` indexes

#include <string>
#include <vector>

#include "pipeline/artifacts/FitInputs.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

// fit_scaling's table, and fit_g0_dz's with `used` (one value per sweep).
void put_g_lin(store::Content& content, const FitInputs& inputs, const std::vector<Sweep>& sweeps);
void put_g_lin(store::Content& content, const FitInputs& inputs, const std::vector<Sweep>& sweeps,
               const std::vector<double>& used);

struct GLinRow {
  double sample = 0, mu = 0, phi = 0, phi_c = 0, phi_c_own = 0, phi_c_samples = 0, dphi = 0,
         amplitudes = 0, g_lin = 0, g_lin_error = 0, slope = 0, plateau = 0, n_used = 0,
         relative_drop = 0, by_static = 0;
  double used = 0;  // NaN when the table has no `used` column
};

struct GLinTable {
  std::vector<GLinRow> rows;
  std::vector<std::string> samples;  // what `sample` indexes
};

GLinTable g_lin_table_of(const store::Artifact& a);

}  // namespace fj::pipeline
