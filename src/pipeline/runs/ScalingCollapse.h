#pragma once
// The fit of the fit_scaling stage (SPEC §4, paper Eq. 3, docs/fit-stages.md): the points of
// every mu > 0 shear with a G_lin above phi_c, the Levenberg-Marquardt fit of
// G / G_lin = F(x) over them with the second plateau excluded, and phi_c's error as the change
// of the fit when every phi - phi_c moves by its state's phi_c error. Two steps, so that the
// stage refuses its inputs before it logs a run.

#include <cstddef>
#include <set>
#include <vector>

#include "analysis/ScalingFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/ScalingArtifact.h"

namespace fj::pipeline {

struct ScalingCandidate {
  std::size_t shear, sweep;  // indices into FitInputs::shears and the sweeps
  ScalingReason reason;      // kUsed, or why the shear is no point of the fit
  double g_frictionless;     // the mu = 0 shear's G at the same phi and gamma0 (NaN: none)
};

struct ScalingCandidates {
  std::vector<ScalingCandidate> rows;       // every mu > 0 shear
  std::vector<analysis::ScalingPoint> points;
  std::vector<std::size_t> point_row;       // the row of each point
  std::set<double> averaged_mu;             // mu whose phi_c is the mean over its find_phic
};

// Throws InputError for a shear whose mu has no find_phic among the inputs, or when fewer
// than 5 points remain (with the count of each reason).
ScalingCandidates scaling_candidates(const std::vector<Sweep>& sweeps, const FitInputs& inputs);

struct ScalingCollapse {
  analysis::ScalingFitResult fit;  // std_errors with phi_c's part in quadrature
  analysis::ScalingParams phi_c_errors;
  std::vector<ScalingRow> table;   // every mu > 0 shear, with x and F of the fit (Fig 4)
};

// The fit, with its progress on stderr.
ScalingCollapse fit_scaling_collapse(const std::vector<Sweep>& sweeps, const FitInputs& inputs,
                                     const ScalingCandidates& candidates,
                                     const analysis::ScalingFitOptions& options);

}  // namespace fj::pipeline
