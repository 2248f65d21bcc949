#include "analysis/Moduli.h"
#include "analysis/Format.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fj::analysis {
namespace {

constexpr double kUniformTolerance = 1e-6;  // |t_k - (t_0 + k h)| <= this * h
constexpr double kAlignTolerance = 1e-9;    // a cycle end within this * h of a sample is on it
constexpr std::size_t kMinSamplesPerPeriod = 8;

// A validated uniform time grid t_k = t_first + k h.
struct Grid {
  double t_first = 0.0;
  double h = 0.0;
  std::size_t n = 0;
  double position(double t) const { return (t - t_first) / h; }  // fractional sample index
};

Grid validate(std::span<const double> t, std::span<const double> sigma,
              const OscillatoryShear& shear) {
  if (t.size() != sigma.size()) {
    throw std::invalid_argument("moduli: " + std::to_string(t.size()) + " times but " +
                                std::to_string(sigma.size()) + " stresses");
  }
  if (t.size() < 4) {
    throw std::invalid_argument("moduli: " + std::to_string(t.size()) +
                                " samples; need at least 4");
  }
  if (!(shear.gamma0 > 0.0) || !std::isfinite(shear.gamma0)) {
    throw std::invalid_argument("moduli: gamma0 = " + fmt(shear.gamma0) + "; need gamma0 > 0");
  }
  if (!(shear.omega > 0.0) || !std::isfinite(shear.omega)) {
    throw std::invalid_argument("moduli: omega = " + fmt(shear.omega) + "; need omega > 0");
  }
  if (!std::isfinite(shear.t0)) throw std::invalid_argument("moduli: t0 is not finite");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(sigma[k])) {
      throw std::invalid_argument("moduli: sample " + std::to_string(k) + " is not finite (t = " +
                                  fmt(t[k]) + ", sigma = " + fmt(sigma[k]) + ")");
    }
  }
  Grid g;
  g.t_first = t.front();
  g.n = t.size();
  g.h = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(g.h > 0.0)) {
    throw std::invalid_argument("moduli: times are not increasing (t_first = " + fmt(t.front()) +
                                ", t_last = " + fmt(t.back()) + ")");
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double expected = g.t_first + static_cast<double>(k) * g.h;
    if (std::abs(t[k] - expected) > kUniformTolerance * g.h) {
      throw std::invalid_argument("moduli: samples are not uniform in time: sample " +
                                  std::to_string(k) + " has t = " + fmt(t[k]) + ", expected " +
                                  fmt(expected) + " for the mean spacing h = " + fmt(g.h));
    }
  }
  const double per_period = shear.period() / g.h;
  if (per_period < static_cast<double>(kMinSamplesPerPeriod)) {
    throw std::invalid_argument("moduli: " + fmt(per_period) +
                                " samples per period (T / h); need at least " +
                                std::to_string(kMinSamplesPerPeriod));
  }
  return g;
}

bool on_sample(double position) {
  return std::abs(position - std::round(position)) <= kAlignTolerance;
}

// The first and one-past-last cycle index completely covered by the grid.
std::pair<std::size_t, std::size_t> complete_cycles(const Grid& g, const OscillatoryShear& s) {
  const double T = s.period();
  const double slack = kAlignTolerance * g.h;
  const double t_last = g.t_first + static_cast<double>(g.n - 1) * g.h;
  const double first = std::max(0.0, std::ceil((g.t_first - slack - s.t0) / T));
  const double end = std::floor((t_last + slack - s.t0) / T);  // cycles n < end end in range
  if (end < first + 1.0) return {0, 0};
  return {static_cast<std::size_t>(first), static_cast<std::size_t>(end)};
}

// Lagrange weights at local coordinate s of the cubic through nodes o[0..3] (integers).
void lagrange_weights(const double o[4], double s, double w[4]) {
  for (int j = 0; j < 4; ++j) {
    double v = 1.0;
    for (int m = 0; m < 4; ++m) {
      if (m != j) v *= (s - o[m]) / (o[j] - o[m]);
    }
    w[j] = v;
  }
}

// Integrates the samples f over [pa, pb] (fractional sample positions, 0 <= pa < pb <= n - 1),
// in units of h. `exact` selects the trapezoid rule (both ends on samples).
double integrate(std::span<const double> f, double pa, double pb, bool exact) {
  const std::size_t n = f.size();
  if (exact) {
    const auto ia = static_cast<std::size_t>(std::llround(pa));
    const auto ib = static_cast<std::size_t>(std::llround(pb));
    double sum = 0.5 * (f[ia] + f[ib]);
    for (std::size_t k = ia + 1; k < ib; ++k) sum += f[k];
    return sum;
  }
  // Composite cubic: on each interval [k, k+1] the cubic through samples k-1..k+2 (shifted
  // inwards at the ends of the record), integrated exactly by 2-point Gauss-Legendre over the
  // part of the interval inside [pa, pb]. On full interior intervals the weights are
  // (-1, 13, 13, -1)/24, which sum over a full aligned period to the rectangle rule.
  const double g = 0.5 / std::sqrt(3.0);
  const auto k_begin = static_cast<std::size_t>(std::max(0.0, std::floor(pa)));
  const auto k_end = std::min(n - 1, static_cast<std::size_t>(std::ceil(pb)));
  double sum = 0.0;
  for (std::size_t k = k_begin; k < k_end; ++k) {
    const double kd = static_cast<double>(k);
    const double s0 = std::max(pa - kd, 0.0);
    const double s1 = std::min(pb - kd, 1.0);
    if (!(s1 > s0)) continue;
    const std::size_t m = std::min(k == 0 ? 0 : k - 1, n - 4);
    const double o[4] = {static_cast<double>(m) - kd, static_cast<double>(m + 1) - kd,
                         static_cast<double>(m + 2) - kd, static_cast<double>(m + 3) - kd};
    const double mid = 0.5 * (s0 + s1);
    const double half = 0.5 * (s1 - s0);
    double wa[4], wb[4];
    lagrange_weights(o, mid - 2.0 * g * half, wa);
    lagrange_weights(o, mid + 2.0 * g * half, wb);
    for (int j = 0; j < 4; ++j) sum += half * (wa[j] + wb[j]) * f[m + static_cast<std::size_t>(j)];
  }
  return sum;
}

// The cubic interpolant of f at fractional position p (the sample itself when p is on one).
double interpolate(std::span<const double> f, double p) {
  if (on_sample(p)) return f[static_cast<std::size_t>(std::llround(p))];
  const std::size_t n = f.size();
  const auto k = static_cast<std::size_t>(std::max(0.0, std::floor(p)));
  const std::size_t m = std::min(k == 0 ? 0 : k - 1, n - 4);
  const double kd = static_cast<double>(k);
  const double o[4] = {static_cast<double>(m) - kd, static_cast<double>(m + 1) - kd,
                       static_cast<double>(m + 2) - kd, static_cast<double>(m + 3) - kd};
  double w[4];
  lagrange_weights(o, p - kd, w);
  double v = 0.0;
  for (int j = 0; j < 4; ++j) v += w[j] * f[m + static_cast<std::size_t>(j)];
  return v;
}

CycleModuli cycle_moduli(std::span<const double> sigma, const Grid& g, const OscillatoryShear& s,
                         std::size_t cycle) {
  const double T = s.period();
  CycleModuli out;
  out.cycle = cycle;
  out.t_begin = s.t0 + static_cast<double>(cycle) * T;
  out.t_end = out.t_begin + T;
  const double pa = std::clamp(g.position(out.t_begin), 0.0, static_cast<double>(g.n - 1));
  const double pb = std::clamp(g.position(out.t_end), 0.0, static_cast<double>(g.n - 1));
  out.exact_rule = on_sample(pa) && on_sample(pb);

  // Mean of the samples in the window: any constant will do (see the header); this one is
  // close to the cycle mean, which keeps the integrands small.
  const auto lo = static_cast<std::size_t>(std::ceil(pa - kAlignTolerance));
  const auto hi = static_cast<std::size_t>(std::floor(pb + kAlignTolerance));
  double offset = 0.0;
  for (std::size_t k = lo; k <= hi; ++k) offset += sigma[k];
  offset /= static_cast<double>(hi - lo + 1);

  std::vector<double> fc(g.n, 0.0), fs(g.n, 0.0), f1(g.n, 0.0);
  // Only samples the stencils can reach (one beyond each end, three at the record's ends).
  const std::size_t k0 = lo >= 3 ? lo - 3 : 0;
  const std::size_t k1 = std::min(g.n - 1, hi + 3);
  for (std::size_t k = k0; k <= k1; ++k) {
    const double phase = s.omega * (g.t_first + static_cast<double>(k) * g.h - s.t0);
    const double ds = sigma[k] - offset;
    fc[k] = ds * std::cos(phase);
    fs[k] = ds * std::sin(phase);
    f1[k] = ds;
  }
  const double norm = s.omega * g.h / (std::numbers::pi * s.gamma0);
  out.storage = -norm * integrate(fc, pa, pb, out.exact_rule);
  out.loss = norm * integrate(fs, pa, pb, out.exact_rule);
  out.mean_stress = offset + g.h * integrate(f1, pa, pb, out.exact_rule) / T;
  return out;
}

}  // namespace

double OscillatoryShear::period() const {
  return 2.0 * std::numbers::pi / omega;
}

double OscillatoryShear::strain(double t) const {
  const double s = std::sin(0.5 * omega * (t - t0));
  return 2.0 * gamma0 * s * s;  // 1 - cos x = 2 sin^2(x/2)
}

std::vector<CycleModuli> moduli_per_cycle(std::span<const double> t, std::span<const double> sigma,
                                          const OscillatoryShear& shear) {
  const Grid g = validate(t, sigma, shear);
  const auto [first, end] = complete_cycles(g, shear);
  if (end <= first) {
    throw std::invalid_argument("moduli: the samples (t = " + fmt(t.front()) + " .. " +
                                fmt(t.back()) + ") cover no complete cycle of period " +
                                fmt(shear.period()) + " starting at t0 = " + fmt(shear.t0));
  }
  std::vector<CycleModuli> out;
  out.reserve(end - first);
  for (std::size_t c = first; c < end; ++c) out.push_back(cycle_moduli(sigma, g, shear, c));
  return out;
}

const CycleModuli& reported_cycle(const std::vector<CycleModuli>& cycles) {
  if (cycles.empty()) throw std::invalid_argument("reported_cycle: no complete cycle");
  return cycles.back();
}

CycleModuli last_cycle_moduli(std::span<const double> t, std::span<const double> sigma,
                              const OscillatoryShear& shear) {
  return reported_cycle(moduli_per_cycle(t, sigma, shear));  // throws when no cycle is complete
}

StressStrainLoop stress_strain_loop(std::span<const double> t, std::span<const double> sigma,
                                    const OscillatoryShear& shear, std::size_t cycle) {
  const Grid g = validate(t, sigma, shear);
  const auto [first, end] = complete_cycles(g, shear);
  if (cycle == kLastCycle) {
    if (end <= first) throw std::invalid_argument("stress_strain_loop: no complete cycle");
    cycle = end - 1;
  }
  if (cycle < first || cycle >= end) {
    throw std::invalid_argument(
        "stress_strain_loop: cycle " + std::to_string(cycle) +
        " is not completely covered by the samples (complete cycles: " + std::to_string(first) +
        " .. " + (end > first ? std::to_string(end - 1) : std::string("none")) + ")");
  }
  const double T = shear.period();
  const double t_begin = shear.t0 + static_cast<double>(cycle) * T;
  const double pa = std::clamp(g.position(t_begin), 0.0, static_cast<double>(g.n - 1));
  const double pb = std::clamp(g.position(t_begin + T), 0.0, static_cast<double>(g.n - 1));
  StressStrainLoop loop;
  loop.cycle = cycle;
  loop.sigma_at_zero = interpolate(sigma, pa);
  const auto lo = static_cast<std::size_t>(std::ceil(pa - kAlignTolerance));
  const auto hi = static_cast<std::size_t>(std::floor(pb + kAlignTolerance));
  for (std::size_t k = lo; k <= hi; ++k) {
    loop.t.push_back(t[k]);
    loop.gamma.push_back(shear.strain(t[k]));
    loop.dsigma.push_back(sigma[k] - loop.sigma_at_zero);
  }
  return loop;
}

}  // namespace fj::analysis
