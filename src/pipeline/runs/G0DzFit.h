#pragma once
// The fit of the fit_g0_dz stage (SPEC §4, paper Eq. 8, docs/fit-stages.md): per mu,
// G_lin = G0 + A (phi - phi_c)^a over the states that have a G_lin above phi_c, with phi_c's
// error propagated; then G0 = c + s (Z0 - Z_iso) over the mu > 0 (Z_iso = 3 for frictional
// disks). Two steps, so that the stage refuses its inputs before it logs a run.

#include <cstddef>
#include <map>
#include <vector>

#include "analysis/LineFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "params/Params.h"

namespace fj::pipeline {

// The states of the fit with their G_lin: extrapolated from each state's shears, or with
// fit.g_lin_method = static and no shears the states at phi_c + each of kG0StaticDphiKey
// (StageKeys.h) of every sample (G_static of its linear artifact).
std::vector<Sweep> g0_dz_sweeps(const FitInputs& inputs, const params::Params& p);

// The states and find_phic artifacts of one mu.
struct G0MuStates {
  std::vector<std::size_t> sweeps;  // with G_lin and phi > phi_c
  double phi_c_sum = 0.0, z0_raw_sum = 0.0;
  std::vector<double> z0;   // one per find_phic artifact at this mu
  std::size_t samples = 0;  // find_phic artifacts at this mu
};

struct G0DzStates {
  std::map<double, G0MuStates> by_mu;
  std::vector<double> used;  // per sweep: 1 when in its mu's fit
};

// Groups the states by mu. Throws InputError for a state whose mu has no find_phic among the
// inputs, or when no mu > 0 has the 4 states the fit of 3 parameters needs.
G0DzStates group_g0_states(const std::vector<Sweep>& sweeps, const FitInputs& inputs);

struct G0DzFit {
  std::vector<G0MuRow> per_mu;
  // NaN (with n) when fewer than 2 mu > 0 of different Z0 converged: a result, not a crash.
  analysis::LineFit line;
};

// The fits, with their progress on stderr.
G0DzFit fit_g0_dz(const std::vector<Sweep>& sweeps, const G0DzStates& states);

}  // namespace fj::pipeline
