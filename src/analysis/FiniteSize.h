#pragma once
// How the answers move with N (issue 14): per (N, mu), phi_c as the mean and standard error
// over the samples' find_phic, and Z0, G0, a as the fit_g0_dz of that N gives them (their
// errors: Z0's over samples, G0's and a's from the fit, phi_c's included). One rule for the
// report's finite-size table and the finite_size figure alike.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fj::analysis {

struct SizeSample {  // one sample's find_phic at one N
  std::int64_t n = 0;
  double mu = 0.0, phi_c = 0.0;
};

struct SizeFit {  // one row of the per_mu table of the fit_g0_dz at one N
  std::int64_t n = 0;
  double mu = 0.0, z0 = 0.0, z0_error = 0.0, g0 = 0.0, g0_error = 0.0, a = 0.0, a_error = 0.0;
  bool converged = false;
  double fit_samples = 0.0;  // the samples Z0 is averaged over
  double fit_dof = NAN;      // the dof of the G0 and a errors
};

struct SizePoint {
  std::int64_t n = 0;
  double mu = 0.0;
  std::size_t samples = 0;
  double phi_c = 0.0, phi_c_error = 0.0;  // mean, standard error (NaN with one sample)
  double z0 = 0.0, z0_error = 0.0, g0 = 0.0, g0_error = 0.0, a = 0.0, a_error = 0.0;
  bool converged = false;  // the G_lin = G0 + A dphi^a fit at that (N, mu)
  double fit_samples = 0.0, fit_dof = NAN;  // SizeFit's
};

// One point per fit row, ascending in N then mu; the samples are those of the same N and mu
// (to 1e-12 relative). A fit row without a sample has samples = 0 and phi_c NaN.
std::vector<SizePoint> finite_size_points(const std::vector<SizeSample>& samples,
                                          const std::vector<SizeFit>& fits);

}  // namespace fj::analysis
