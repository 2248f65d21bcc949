// Storage and loss moduli from a sampled stress series (SPEC §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "Noise.h"
#include "analysis/Moduli.h"

namespace fj::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// sigma = G gamma(t) + (G''/omega) gammadot(t) + c, the linear viscoelastic response.
struct Series {
  std::vector<double> t, sigma;
};

Series linear_response(const OscillatoryShear& s, double g, double g2, double c, double t_first,
                       double h, std::size_t n) {
  Series out;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = t_first + static_cast<double>(k) * h;
    const double rate = s.gamma0 * s.omega * std::sin(s.omega * (t - s.t0));
    out.t.push_back(t);
    out.sigma.push_back(g * s.strain(t) + (g2 / s.omega) * rate + c);
  }
  return out;
}

// Integer samples per period, first sample at t0: every cycle uses the trapezoid rule, which is
// exact for sinusoids, even with a residual stress 1e4 times G gamma0.
TEST(Moduli, ExactForSinusoidsOnAlignedSamples) {
  const OscillatoryShear s{1e-6, 1e-4, 0.0};
  const double g = 0.37, g2 = 0.012, c = 5e-3;
  const std::size_t per_period = 200;
  const double h = s.period() / per_period;
  const Series d = linear_response(s, g, g2, c, 0.0, h, 3 * per_period + 1);
  const auto cycles = moduli_per_cycle(d.t, d.sigma, s);
  ASSERT_EQ(cycles.size(), 3u);
  for (std::size_t n = 0; n < cycles.size(); ++n) {
    EXPECT_EQ(cycles[n].cycle, n);
    EXPECT_TRUE(cycles[n].exact_rule);
    EXPECT_NEAR(cycles[n].storage, g, 1e-9 * g);
    EXPECT_NEAR(cycles[n].loss, g2, 1e-9 * g);
    // Mean of G gamma over a cycle is G gamma0.
    EXPECT_NEAR(cycles[n].mean_stress, c + g * s.gamma0, 1e-12 * c);
  }
  const CycleModuli last = last_cycle_moduli(d.t, d.sigma, s);
  EXPECT_EQ(last.cycle, 2u);
  EXPECT_NEAR(last.storage, g, 1e-9 * g);
}

// The paper's protocol: omega = 1e-4, dt = 0.05, a sample every 1000 steps gives
// T/h = 1256.637..., not an integer; the record starts mid-cycle and t0 != 0.
TEST(Moduli, NonIntegerSamplesPerPeriodAndOffsetRecord) {
  const OscillatoryShear s{1e-7, 1e-4, 123.4};
  const double g = 0.21, g2 = 3e-4, c = -2e-4;  // c = -1e4 G gamma0
  const double h = 1000 * 0.05;
  const double t_first = s.t0 + 0.3 * s.period();
  const std::size_t n = static_cast<std::size_t>(3.9 * s.period() / h);
  const Series d = linear_response(s, g, g2, c, t_first, h, n);
  const auto cycles = moduli_per_cycle(d.t, d.sigma, s);
  // Samples cover [0.3 T, 4.2 T]: complete cycles 1, 2, 3.
  ASSERT_EQ(cycles.size(), 3u);
  EXPECT_EQ(cycles.front().cycle, 1u);
  EXPECT_EQ(cycles.back().cycle, 3u);
  for (const auto& m : cycles) {
    EXPECT_FALSE(m.exact_rule);
    EXPECT_NEAR(m.storage, g, 1e-6 * g) << "cycle " << m.cycle;
    EXPECT_NEAR(m.loss, g2, 1e-6 * g) << "cycle " << m.cycle;
    EXPECT_NEAR(m.t_end - m.t_begin, s.period(), 1e-9 * s.period());
  }
}

// The non-aligned rule is fourth order: the error falls from ~1e-6 at 31 samples per period to
// ~1e-9 at 126. The residual stress of 1e4 G gamma0 does not enter (the cycle mean is taken out
// before integrating; left in, its quadrature error would be 1e4 times larger than these bounds).
TEST(Moduli, NonAlignedRuleIsFourthOrder) {
  const OscillatoryShear s{1e-7, 1e-4, 0.0};
  const double g = 0.21, g2 = 3e-3, c = 1e4 * g * s.gamma0;
  auto worst = [&](double per_period) {
    const double h = s.period() / per_period;
    const Series d = linear_response(s, g, g2, c, 0.1 * s.period(), h,
                                     static_cast<std::size_t>(3.5 * per_period));
    double e = 0.0;
    for (const auto& m : moduli_per_cycle(d.t, d.sigma, s)) {
      EXPECT_FALSE(m.exact_rule);
      e = std::max({e, std::abs(m.storage - g) / g, std::abs(m.loss - g2) / g});
    }
    return e;
  };
  const double coarse = worst(31.4159), fine = worst(125.664);
  EXPECT_LT(coarse, 1e-5);
  EXPECT_LT(fine, 1e-8);
  EXPECT_GT(coarse / fine, 4.0 * 4.0 * 4.0 * 4.0 / 2.0);  // h^4 or better
}

// Per-cycle values follow a modulus that changes from cycle to cycle (convergence can be seen).
TEST(Moduli, PerCycleValuesFollowTheirOwnCycle) {
  const OscillatoryShear s{1e-6, 2e-3, 0.0};
  const std::vector<double> g_of_cycle = {0.5, 0.42, 0.405, 0.4};
  const std::size_t per_period = 64;
  const double h = s.period() / per_period;
  Series d;
  for (std::size_t k = 0; k <= g_of_cycle.size() * per_period; ++k) {
    const double t = static_cast<double>(k) * h;
    const std::size_t cycle = std::min(k / per_period, g_of_cycle.size() - 1);
    d.t.push_back(t);
    // G gamma is C1 across a cycle boundary (gamma and its rate vanish there).
    d.sigma.push_back(g_of_cycle[cycle] * s.strain(t) + 1e-3);
  }
  const auto cycles = moduli_per_cycle(d.t, d.sigma, s);
  ASSERT_EQ(cycles.size(), g_of_cycle.size());
  for (std::size_t n = 0; n < cycles.size(); ++n) {
    EXPECT_NEAR(cycles[n].storage, g_of_cycle[n], 1e-9) << "cycle " << n;
    EXPECT_NEAR(cycles[n].loss, 0.0, 1e-9) << "cycle " << n;
  }
}

// With white noise of standard deviation e on each sample the estimate scatters by
// SE(G) = e sqrt(2/M) / gamma0 (M samples per period); the error must be within 4 SE.
TEST(Moduli, NoiseAveragesOutAtTheExpectedRate) {
  const OscillatoryShear s{1e-6, 1e-4, 0.0};
  const double g = 0.3, g2 = 0.01;
  const std::size_t per_period = 2000;
  const double h = s.period() / per_period;
  Series d = linear_response(s, g, g2, 0.0, 0.0, h, per_period + 1);
  const double e = 0.05 * g * s.gamma0;
  testing::Noise noise(20240611);
  for (double& v : d.sigma) v += e * noise.normal();
  const CycleModuli m = last_cycle_moduli(d.t, d.sigma, s);
  const double se = e * std::sqrt(2.0 / per_period) / s.gamma0;
  EXPECT_LT(std::abs(m.storage - g), 4.0 * se);
  EXPECT_LT(std::abs(m.loss - g2), 4.0 * se);
  EXPECT_GT(std::abs(m.storage - g), 0.0);  // the noise did reach the estimate
}

TEST(Moduli, StressStrainLoopOfTheLastCycle) {
  const OscillatoryShear s{1e-6, 1e-4, 0.0};
  const double g = 0.37, g2 = 0.05, c = 2e-5;
  const double h = s.period() / 100.5;  // the cycle start falls between samples
  const std::size_t n = static_cast<std::size_t>(2.2 * 100.5);
  const Series d = linear_response(s, g, g2, c, 0.0, h, n);
  const StressStrainLoop loop = stress_strain_loop(d.t, d.sigma, s);
  EXPECT_EQ(loop.cycle, 1u);
  EXPECT_NEAR(loop.sigma_at_zero, c, 1e-6 * g * s.gamma0);  // interpolated at t = T
  ASSERT_GT(loop.gamma.size(), 99u);
  ASSERT_EQ(loop.gamma.size(), loop.dsigma.size());
  for (std::size_t k = 0; k < loop.gamma.size(); ++k) {
    const double t = loop.t[k];
    EXPECT_GE(t, s.period());
    EXPECT_LE(t, 2.0 * s.period());
    EXPECT_DOUBLE_EQ(loop.gamma[k], s.strain(t));
    // sigma - sigma(0) = G gamma + G'' gamma0 sin(omega t): the ellipse of a linear response.
    EXPECT_NEAR(loop.dsigma[k], g * loop.gamma[k] + g2 * s.gamma0 * std::sin(s.omega * t),
                1e-6 * g * s.gamma0);
  }
  EXPECT_THROW(stress_strain_loop(d.t, d.sigma, s, 2), std::invalid_argument);
}

TEST(Moduli, RejectsBadInputNamingTheValue) {
  const OscillatoryShear s{1e-6, 1e-4, 0.0};
  const double h = s.period() / 50;
  Series d = linear_response(s, 0.3, 0.0, 0.0, 0.0, h, 101);
  auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Series bad = d;
  bad.t[40] += 0.01 * h;  // not uniform
  EXPECT_NE(message([&] { (void)moduli_per_cycle(bad.t, bad.sigma, s); }).find("sample 40"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)moduli_per_cycle(d.t, d.sigma, {0.0, 1e-4, 0.0});
            }).find("gamma0 = 0"),
            std::string::npos);
  std::vector<double> short_t(d.t.begin(), d.t.begin() + 40),
      short_s(d.sigma.begin(), d.sigma.begin() + 40);
  EXPECT_NE(message([&] { (void)moduli_per_cycle(short_t, short_s, s); }).find("no complete"),
            std::string::npos);
  std::vector<double> sparse_t = {0.0, 0.3 * s.period(), 0.6 * s.period(), 0.9 * s.period(),
                                  1.2 * s.period()};
  std::vector<double> sparse_s(5, 0.0);
  EXPECT_NE(
      message([&] { (void)moduli_per_cycle(sparse_t, sparse_s, s); }).find("samples per period"),
      std::string::npos);
  bad = d;
  bad.sigma[7] = std::nan("");
  EXPECT_NE(message([&] { (void)moduli_per_cycle(bad.t, bad.sigma, s); }).find("sample 7"),
            std::string::npos);
  bad.sigma.pop_back();
  EXPECT_THROW((void)moduli_per_cycle(bad.t, bad.sigma, s), std::invalid_argument);
}

TEST(Moduli, TheReportedCycleIsTheLastNotTheStartUp) {
  std::vector<CycleModuli> cycles(3);
  for (std::size_t c = 0; c < 3; ++c) cycles[c].cycle = c, cycles[c].storage = 10.0 - c;
  EXPECT_EQ(reported_cycle(cycles).cycle, 2u);
  EXPECT_EQ(reported_cycle(cycles).storage, 8.0);
  EXPECT_THROW((void)reported_cycle({}), std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
