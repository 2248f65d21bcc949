#pragma once
// The fit_scaling artifact (SPEC §4, paper Eq. 3): the scaling collapse G / G_lin = F(x), its one
// writer and its one reader (docs/store.md, "Layouts"; docs/fit-stages.md).
//
//   fit/scaling     fit scalars, in this order: b1, b2, A0, A1, c (= A1) with standard errors
//                   (phi_c's error included); b1_phi_c, b2_phi_c, A0_phi_c, A1_phi_c (phi_c's
//                   part of those errors alone), chi2, dof, reduced_chi2, iterations, converged, points, used,
//                   second_plateau, phi_c_averaged_mu (errors NaN); attributes message,
//                   residual
//   fit/covariance  (4, 4) f64: the covariance of (b1, b2, A0, A1); attribute order
//   points          table, one row per mu > 0 shear: sample, mu, phi, phi_c, dphi, gamma0, G,
//                   G_lin, x, G_over_G_lin, F, G_frictionless, used, reason (ScalingReason);
//                   attributes reason_codes, samples (the sorted compress keys `sample` indexes)
//   g_lin           the states' G_lin (GLinTable.h)
//   inputs          shear keys sorted, find_phic keys sorted, linear keys sorted

#include <string>
#include <vector>

#include "analysis/ScalingFit.h"
#include "pipeline/artifacts/FitInputs.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

inline constexpr Layout kScalingLayout{"fit_scaling", 1};

// Why a point is not in the fit (the `reason` column).
enum class ScalingReason {
  kUsed = 0,
  kSecondPlateau = 1,
  kNoGLin = 2,
  kNotAbovePhiC = 3,
  kNonPositiveG = 4
};

struct ScalingRow {
  double sample = 0, mu = 0, phi = 0, phi_c = 0, dphi = 0, gamma0 = 0, g = 0, g_lin = 0, x = 0,
         g_over_g_lin = 0, f = 0, g_frictionless = 0, used = 0;
  ScalingReason reason = ScalingReason::kUsed;
};

// fit/scaling and fit/covariance from `fit` (whose errors already include phi_c's) and
// `phi_c_errors` (phi_c's part alone), points from `rows` (its `points` is rows.size()), and the
// g_lin table of `sweeps`.
void put_scaling(store::Content& content, const analysis::ScalingFitResult& fit,
                 const analysis::ScalingParams& phi_c_errors, std::size_t phi_c_averaged_mu, const std::vector<ScalingRow>& rows,
                 const FitInputs& inputs, const std::vector<Sweep>& sweeps);

struct Estimate {
  double value = 0.0, error = 0.0;
};

struct ScalingOutput {
  std::string key;
  Estimate b1, b2, a0, a1, c;
  analysis::ScalingParams phi_c_errors;  // phi_c's part of the errors above (NaN: not written)
  double chi2 = 0, dof = 0, reduced_chi2 = 0, iterations = 0;
  bool converged = false;
  double points = 0, used = 0, second_plateau = 0, phi_c_averaged_mu = 0;
  std::string message;
  std::vector<double> covariance;  // 4 x 4, (b1, b2, A0, A1)
  std::vector<ScalingRow> rows;    // the points table
  std::vector<std::string> samples;  // the sorted compress keys its `sample` column indexes
};

// InputError when `a` is not a fit_scaling artifact.
ScalingOutput scaling_output(const store::Artifact& a);

}  // namespace fj::pipeline
