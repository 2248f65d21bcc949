#pragma once
// Storage and loss moduli from a sampled shear-stress series under
// gamma(t) = gamma0 (1 - cos omega (t - t0)) (SPEC §3-§4):
//   G   = -(omega / pi) int_cycle sigma(t) cos(omega (t - t0)) dt / gamma0,
//   G'' =  (omega / pi) int_cycle sigma(t) sin(omega (t - t0)) dt / gamma0,
// over the cycles [t0 + n T, t0 + (n + 1) T], T = 2 pi / omega, n = 0, 1, ...
//
// Samples must be uniform in time (any interval h, e.g. every k-th MD step) and need not start
// or end on a cycle boundary. Integration rule (docs/analysis.md):
//  - when both ends of a cycle fall on samples (T / h an integer, to 1e-9 h), the trapezoid rule
//    over the full period; for a periodic integrand this is the rectangle rule, exact for
//    trigonometric polynomials of degree < T / h, hence exact to rounding for sinusoids;
//  - otherwise the composite rule that integrates the local cubic (4-point Lagrange) interpolant
//    of the integrand exactly, including the partial intervals at both ends: error O((omega h)^4).
// The cycle's mean stress is subtracted before integrating (the exact integrals of a constant
// times cos and sin over a period vanish), so that a residual stress much larger than
// G gamma0 does not leak into G through the quadrature error of the second rule.

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace fj::analysis {

struct OscillatoryShear {
  double gamma0 = 0.0;  // > 0
  double omega = 0.0;   // > 0
  double t0 = 0.0;      // time at which gamma = 0 and the first cycle starts

  double period() const;
  double strain(double t) const;  // gamma0 (1 - cos omega (t - t0)), without cancellation
};

struct CycleModuli {
  std::size_t cycle = 0;  // n: the cycle is [t0 + n T, t0 + (n + 1) T]
  double t_begin = 0.0;
  double t_end = 0.0;
  double storage = 0.0;      // G
  double loss = 0.0;         // G''
  double mean_stress = 0.0;  // (1/T) int_cycle sigma dt
  bool exact_rule = false;   // true: trapezoid over a sample-aligned period
};

// G and G'' of every complete cycle covered by the samples, in time order. Throws
// std::invalid_argument (naming the offending value) when: sizes differ, fewer than 4 samples,
// a value is not finite, t is not strictly increasing and uniform (to 1e-6 h), gamma0 or omega
// is not > 0, fewer than 8 samples per period, or no complete cycle is covered.
std::vector<CycleModuli> moduli_per_cycle(std::span<const double> t, std::span<const double> sigma,
                                          const OscillatoryShear& shear);

// The cycle whose G and G'' a shear reports (the shear stage's G, find_phic's test, the fits'
// G): the last complete one, since the first holds the start-up from rest. The one place of
// that rule. std::invalid_argument when `cycles` is empty.
const CycleModuli& reported_cycle(const std::vector<CycleModuli>& cycles);

// The reported cycle of the samples (moduli_per_cycle's checks).
CycleModuli last_cycle_moduli(std::span<const double> t, std::span<const double> sigma,
                              const OscillatoryShear& shear);

// The stress-strain loop of one cycle (SPEC §5, Figs 2 and S3): the samples with t in the cycle,
// as (gamma(t_k), sigma_k - sigma(gamma = 0)), where sigma(gamma = 0) is sigma at the cycle's
// start (the sample there, or the cubic interpolant between samples).
struct StressStrainLoop {
  std::size_t cycle = 0;
  double sigma_at_zero = 0.0;
  std::vector<double> t;
  std::vector<double> gamma;
  std::vector<double> dsigma;
};

inline constexpr std::size_t kLastCycle = std::numeric_limits<std::size_t>::max();

// `cycle` = kLastCycle selects the last complete one; a cycle that is not completely covered
// throws std::invalid_argument.
StressStrainLoop stress_strain_loop(std::span<const double> t, std::span<const double> sigma,
                                    const OscillatoryShear& shear, std::size_t cycle = kLastCycle);

}  // namespace fj::analysis
