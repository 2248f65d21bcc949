#pragma once
// The phi_c of a sample (a compress artifact): the one rule for the fits, the figures and the
// report. A sample's own find_phic gives it, with its error (the save grid's step at phi_c /
// sqrt 12). When that is not among the find_phic artifacts at hand, the mean phi_c of those with
// the same mu stands in, flagged as not its own (phi - phi_c is then off by the sample spread,
// ~1e-3 at N = 500), with the error the larger of their standard error and their grid error;
// with neither there is none.
//
// Header-only over the caller's row type (pipeline::PhicInput, report::Phic: any type with
// `sample`, `mu`, `phi_c` and `phi_c_error`), so that the report, which reads no HDF5, uses the
// same rule as the fits and the figures.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fj::pipeline {

struct SamplePhiC {
  double value = std::numeric_limits<double>::quiet_NaN();
  double error = std::numeric_limits<double>::quiet_NaN();
  bool own = false;         // the sample's own find_phic
  std::size_t samples = 0;  // find_phic artifacts it is the mean of (1 when own; 0: none)
  bool found() const { return samples > 0; }
};

// `mu` is the sample's friction (equal, not close: both are the same recorded value); the mean
// and the spread are summed in the order of `phic`.
template <class Phic>
SamplePhiC phi_c_of(const std::string& sample, double mu, const std::vector<Phic>& phic) {
  SamplePhiC out;
  std::vector<double> same_mu;
  double grid = 0.0;
  for (const Phic& f : phic) {
    if (f.sample == sample) {
      out.value = f.phi_c;
      out.error = f.phi_c_error;
      out.own = true;
      out.samples = 1;
      return out;
    }
    if (f.mu == mu) {
      same_mu.push_back(f.phi_c);
      grid = std::max(grid, f.phi_c_error);
    }
  }
  if (same_mu.empty()) return out;
  const double n = static_cast<double>(same_mu.size());
  double sum = 0.0;
  for (double v : same_mu) sum += v;
  out.value = sum / n;
  double ss = 0.0;
  for (double v : same_mu) ss += (v - out.value) * (v - out.value);
  const double se = same_mu.size() > 1 ? std::sqrt(ss / (n - 1.0) / n) : 0.0;
  out.error = std::max(se, grid);
  out.samples = same_mu.size();
  return out;
}

}  // namespace fj::pipeline
