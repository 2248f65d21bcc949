#include "analysis/FiniteSize.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fj::analysis {

namespace {

bool same(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(a)); }

}  // namespace

std::vector<SizePoint> finite_size_points(const std::vector<SizeSample>& samples,
                                          const std::vector<SizeFit>& fits) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<SizePoint> out;
  for (const SizeFit& f : fits) {
    SizePoint p;
    p.n = f.n, p.mu = f.mu, p.z0 = f.z0, p.z0_error = f.z0_error, p.g0 = f.g0;
    p.g0_error = f.g0_error, p.a = f.a, p.a_error = f.a_error, p.converged = f.converged;
    p.fit_samples = f.fit_samples, p.fit_dof = f.fit_dof;
    double sum = 0.0;
    std::vector<double> v;
    for (const SizeSample& s : samples)
      if (s.n == f.n && same(s.mu, f.mu)) v.push_back(s.phi_c), sum += s.phi_c;
    p.samples = v.size();
    p.phi_c = v.empty() ? kNaN : sum / static_cast<double>(v.size());
    p.phi_c_error = kNaN;
    if (v.size() >= 2) {
      double ss = 0.0;
      for (double x : v) ss += (x - p.phi_c) * (x - p.phi_c);
      p.phi_c_error = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
    }
    out.push_back(p);
  }
  std::stable_sort(out.begin(), out.end(), [](const SizePoint& x, const SizePoint& y) {
    return x.n != y.n ? x.n < y.n : x.mu < y.mu;
  });
  return out;
}

}  // namespace fj::analysis
