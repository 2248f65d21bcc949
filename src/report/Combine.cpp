#include "report/Combine.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace fj::report {

Combined combine(const std::vector<Estimate>& parts) {
  Combined c;
  std::vector<Estimate> used;
  for (const Estimate& p : parts) {
    if (!std::isfinite(p.value) || !std::isfinite(p.error) || p.error < 0.0) {
      ++c.left_out;
      continue;
    }
    Estimate q = p;
    q.error = std::max(q.error, 1e-12 * std::max(1.0, std::fabs(q.value)));
    used.push_back(q);
  }
  c.used = used.size();
  if (used.empty()) return c;
  double sw = 0.0, swv = 0.0;
  for (const Estimate& p : used) {
    const double w = 1.0 / (p.error * p.error);
    sw += w;
    swv += w * p.value;
  }
  const double mean = swv / sw;
  for (const Estimate& p : used) c.chi2 += (p.value - mean) * (p.value - mean) / (p.error * p.error);
  c.estimate.value = mean;
  c.estimate.error = 1.0 / std::sqrt(sw);
  const double n = static_cast<double>(used.size());
  if (used.size() > 1 && c.chi2 / (n - 1.0) > 1.0) {
    c.scaled = true;
    c.estimate.error *= std::sqrt(c.chi2 / (n - 1.0));
    c.estimate.dof = n - 1.0;
    return c;
  }
  // Welch-Satterthwaite: var = sum_i (w_i / sw)^2 sigma_i^2 = 1 / sw; dof = var^2 / sum_i
  // ((w_i / sw)^2 sigma_i^2)^2 / dof_i.
  double denominator = 0.0;
  for (const Estimate& p : used) {
    const double w = 1.0 / (p.error * p.error), term = (w / sw) * (w / sw) * p.error * p.error;
    if (std::isfinite(p.dof)) denominator += term * term / p.dof;
  }
  const double var = 1.0 / sw;
  c.estimate.dof = denominator > 0.0 ? var * var / denominator : INFINITY;
  return c;
}

std::string combine_text(const Combined& c) {
  if (c.used == 0) return "no part to combine";
  std::string s = "inverse-variance mean of " + std::to_string(c.used);
  if (c.used > 1)
    s += "; chi2/(n-1) = " + fmt(c.chi2 / static_cast<double>(c.used - 1)) +
         (c.scaled ? ": error scaled by its square root, dof n-1" : ": consistent, dof from the parts'");
  return s;
}

}  // namespace fj::report
