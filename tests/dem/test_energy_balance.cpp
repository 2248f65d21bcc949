// Test 6: energy balance over one shear cycle of a frictional packing. The work done through
// the Lees-Edwards boundary, W = int gammadot L^2 sigma_yx dt (sigma_yx is the component
// conjugate to the SLLOD strain rate), equals the change of kinetic (translational and
// rotational) and elastic (normal and tangential spring) energy plus what the dashpots and
// sliding dissipated, plus the spring energy of contacts that opened.
//
// Tolerance: the leapfrog samples forces and half-step velocities at slightly different times,
// so the balance holds only up to the time step. Measured: 2.8e-4 of the work at dt = 0.05 and
// 2.5e-5 at dt = 0.0125 (about second order). Asserted: below 1e-3 at dt = 0.05, and at least
// 4 times smaller at dt/4.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "Packings.h"
#include "dem/Observables.h"

namespace fj::dem {
namespace {

struct Balance {
  double work, dissipated, energy_change, sliding_fraction;
  double imbalance() const { return std::fabs(work - dissipated - energy_change) / std::fabs(work); }
};

double total_energy(const StepSample& s) {
  return s.kinetic_translational + s.kinetic_rotational + s.elastic_normal +
         s.elastic_tangential;
}

Balance one_cycle(const SystemState& packing, double dt) {
  const double omega = 0.02, gamma0 = 0.01;
  SystemState s = packing;
  s.dt = dt;
  Simulation sim(s, testing::friction(0.2), ShearProtocol{gamma0, omega}, {dt, 0.3, 1});
  const double L2 = sim.box().area();
  const auto steps = static_cast<std::uint64_t>(std::llround(2.0 * std::numbers::pi / omega / dt));
  Balance b{0.0, 0.0, 0.0, 0.0};
  double e0 = 0.0, e1 = 0.0;
  std::uint64_t slides = 0, contacts = 0;
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step(true);
    const StepSample& m = sim.sample();
    if (n == 0) e0 = total_energy(m);
    e1 = total_energy(m);
    const double sigma_yx = stress(m, std::sqrt(L2)).yx;
    if (n > 0) {  // the balance runs from the first sample to the last
      b.work += dt * m.strain_rate * L2 * sigma_yx;
      b.dissipated += dt * (m.dashpot_power + m.slip_power) + m.broken_spring_energy;
    }
    slides += m.sliding;
    contacts += m.contacts;
  }
  b.energy_change = e1 - e0;
  b.sliding_fraction = static_cast<double>(slides) / static_cast<double>(contacts);
  return b;
}

TEST(EnergyBalance, OneShearCycleOfAFrictionalPacking) {
  const SystemState packing = testing::packed(150, 0.86, 5, 3000);
  const Balance coarse = one_cycle(packing, 0.05);
  EXPECT_GT(coarse.work, 0.0) << "a dissipative cycle takes work";
  EXPECT_GT(coarse.sliding_fraction, 0.01) << "sliding is exercised";
  EXPECT_LT(coarse.imbalance(), 1e-3) << "W " << coarse.work << " D " << coarse.dissipated
                                      << " dE " << coarse.energy_change;
  const Balance fine = one_cycle(packing, 0.0125);
  std::printf("energy balance over one cycle: W = %.4e, imbalance %.2e (dt 0.05), %.2e (dt 0.0125)\n",
              coarse.work, coarse.imbalance(), fine.imbalance());
  EXPECT_LT(fine.imbalance(), coarse.imbalance() / 4.0)
      << "imbalance " << fine.imbalance() << " at dt/4 vs " << coarse.imbalance();
}

}  // namespace
}  // namespace fj::dem
