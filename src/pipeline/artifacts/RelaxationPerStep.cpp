#include "pipeline/artifacts/RelaxationPerStep.h"

#include <cmath>
#include <limits>

namespace fj::pipeline {

namespace {
// phi_c is one of the index's own phi; a saved phi a rounding away from a bound is on its side.
constexpr double kPhiTol = 1e-9;

double mean_relax_time(const std::vector<CompressRow>& index, double lo, double hi) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const CompressRow& r : index)
    if (r.phi >= lo - kPhiTol && r.phi < hi - kPhiTol && std::isfinite(r.relax_time)) {
      sum += r.relax_time;
      ++n;
    }
  return n > 0 ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

double relaxation_per_step(const std::vector<CompressRow>& index, double phi_c) {
  if (!std::isfinite(phi_c)) return std::numeric_limits<double>::quiet_NaN();
  const double near = mean_relax_time(index, phi_c - kCreepWindow, phi_c);
  if (std::isfinite(near)) return near;
  return mean_relax_time(index, -std::numeric_limits<double>::infinity(), phi_c);
}

}  // namespace fj::pipeline
