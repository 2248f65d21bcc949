// The kinetic part of the stress, sigma_ab = -(1/L^2) sum_i p_i,a p_i,b / m_i (SPEC §3), against
// gases of disks that never touch, where it is all there is. It decides phi_c at small N
// (params/quick.yaml): an unjammed state's G at small gamma0 is its kinetic stress.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/Observables.h"
#include "dem/Random.h"
#include "dem/Simulation.h"

namespace fj::dem {
namespace {

// side x side disks, bidisperse, on a square lattice of `spacing`: no two within reach.
SystemState lattice_gas(std::size_t side, double spacing) {
  SystemState s;
  s.box.L = static_cast<double>(side) * spacing;
  for (std::size_t a = 0; a < side; ++a)
    for (std::size_t b = 0; b < side; ++b)
      s.particles.add(-0.5 * s.box.L + (static_cast<double>(a) + 0.5) * spacing,
                      -0.5 * s.box.L + (static_cast<double>(b) + 0.5) * spacing,
                      (a + b) % 2 == 0 ? kLargeDiameter : kLargeDiameter / kSizeRatio);
  return s;
}

struct KineticTensor {
  double xx = 0, xy = 0, yy = 0;
};

KineticTensor kinetic(const Particles& p) {
  KineticTensor k;
  for (std::size_t i = 0; i < p.size(); ++i) {
    k.xx += p.px[i] * p.px[i] / p.mass[i];
    k.xy += p.px[i] * p.py[i] / p.mass[i];
    k.yy += p.py[i] * p.py[i] / p.mass[i];
  }
  return k;
}

// Relative agreement to a few roundings of sums of positive terms.
void expect_close(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 1e-13 * std::fabs(want)) << what;
}

TEST(KineticStress, KnownMomentaOfDisksThatNeverTouch) {
  SystemState s = lattice_gas(4, 4.0);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.px[i] = 1e-3 * (static_cast<double>(i) - 7.5);
    s.particles.py[i] = 4e-4 * static_cast<double>(i % 5) - 3e-4;
  }
  const double L = s.box.L, n = static_cast<double>(s.particles.size());
  const KineticTensor k = kinetic(s.particles);
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});

  const StepSample m = sim.measure();
  EXPECT_EQ(m.contacts, 0u);
  EXPECT_EQ(m.wxx, 0.0);
  EXPECT_EQ(m.wxy, 0.0);
  const StressTensor st = stress(m, L);
  expect_close(st.xx, -k.xx / (L * L), "sigma_xx");
  expect_close(st.xy, -k.xy / (L * L), "sigma_xy");
  expect_close(st.yx, -k.xy / (L * L), "sigma_yx: the kinetic part is symmetric");
  expect_close(st.yy, -k.yy / (L * L), "sigma_yy");
  EXPECT_LT(st.xx, 0.0) << "a gas pushes on the walls: compressive, tension is positive";
  // The ideal gas law, P = N T / L^2 with the T of SPEC §1.
  expect_close(st.pressure(), n * temperature(m, s.particles.size()) / (L * L), "P = N T / L^2");

  // Without forces or shear the momenta do not change, and a step's kinetic part (momenta
  // averaged over the step) is the same tensor.
  sim.step(true);
  EXPECT_EQ(sim.sample().contacts, 0u);
  const StressTensor after = stress(sim.sample(), L);
  expect_close(after.xx, st.xx, "sigma_xx after a step");
  expect_close(after.xy, st.xy, "sigma_xy after a step");
  expect_close(after.yy, st.yy, "sigma_yy after a step");
}

TEST(KineticStress, ThermalGasGivesMinusNTOverLSquaredOnTheDiagonalAndNoShearStress) {
  const std::size_t side = 128;  // N = 16384: a per-component standard error of sqrt(2/N) = 1.1%
  SystemState s = lattice_gas(side, 3.0);
  const double T = 1e-8;  // T_th: the temperature of the states that find_phic shears
  Random rng(11);
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {  // Maxwell-Boltzmann: p_a ~ N(0, m T)
    const double r = std::sqrt(-2.0 * std::log(1.0 - rng.uniform()));
    const double angle = 2.0 * std::numbers::pi * rng.uniform();
    p.px[i] = std::sqrt(p.mass[i] * T) * r * std::cos(angle);
    p.py[i] = std::sqrt(p.mass[i] * T) * r * std::sin(angle);
  }
  const double L = s.box.L, n = static_cast<double>(p.size()), scale = n * T / (L * L);
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  const StepSample m = sim.measure();
  ASSERT_EQ(m.contacts, 0u);
  const StressTensor st = stress(m, L);
  // <sum p_x^2 / m> = N T with standard deviation sqrt(2 N) T; <sum p_x p_y / m> = 0 with
  // sqrt(N) T. Five standard errors:
  EXPECT_NEAR(st.xx / -scale, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(st.yy / -scale, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(st.xy / scale, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(temperature(m, p.size()) / T, 1.0, 5.0 / std::sqrt(n));
  expect_close(st.pressure(), n * temperature(m, p.size()) / (L * L), "P = N T / L^2");
}

// SLLOD moves peculiar momenta by dp_x/dt = -gammadot p_y between collisions, so the kinetic
// shear stress of a free gas follows the strain: K_xy(t) = K_xy(0) - (gamma(t) - gamma(0)) K_yy.
// The kinetic part of sigma_xy is what an unjammed state's G is made of.
TEST(KineticStress, FreeGasUnderSllodShearFollowsTheStrain) {
  SystemState s = lattice_gas(10, 3.0);
  Random rng(5);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.px[i] = 2e-4 * (rng.uniform() - 0.5);
    s.particles.py[i] = 2e-4 * (rng.uniform() - 0.5);
  }
  const KineticTensor k0 = kinetic(s.particles);
  const double L = s.box.L, dt = 0.05;
  const ShearProtocol shear{0.5, 0.01};  // gamma(0) = 0 and gammadot(0) = 0
  Simulation sim(s, ContactLaw{}, shear, {dt, 0.3, 1});
  const auto quarter = static_cast<std::uint64_t>(0.5 * std::numbers::pi / shear.omega / dt);
  double largest_change = 0.0;
  for (std::uint64_t step = 0; step < quarter; ++step) {
    sim.step(step % 100 == 0);
    const StepSample& m = sim.sample();
    if (m.measured) {
      ASSERT_EQ(m.contacts, 0u) << "the gas must stay free";
    }
    // A step's kinetic part uses the momenta averaged over the step, at t_n: the strain
    // increments enter by the trapezoid rule, off from gamma(t_n) by at most
    // t dt^2 max|gammadot''| / 12 = t dt^2 gamma0 omega^3 / 12.
    const double t = m.time;
    const double rule = t * dt * dt * shear.gamma0 * std::pow(shear.omega, 3) / 12.0;
    const double want = k0.xy - m.strain * k0.yy;
    ASSERT_NEAR(m.kxy, want, (rule + 1e-12) * k0.yy) << "at t = " << t;
    EXPECT_NEAR(m.kyy, k0.yy, 1e-12 * k0.yy) << "p_y does not change";
    largest_change = std::max(largest_change, std::fabs(m.kxy - k0.xy));
  }
  EXPECT_GT(largest_change, 0.4 * k0.yy) << "the strain reached about gamma0";
  // Sheared forward, the gas carries a positive shear stress sigma_xy = -K_xy / L^2.
  ASSERT_LT(std::fabs(k0.xy), 0.2 * k0.yy);
  EXPECT_GT(stress(sim.measure(), L).xy, 0.0);
}

}  // namespace
}  // namespace fj::dem
