// Test 1: two large disks colliding head-on. The damped linear spring has the analytic
// restitution coefficient e = exp(-pi g / sqrt(w0^2 - g^2)), g = eta_n / (2 m*), w0^2 = k_n / m*,
// m* the reduced mass; for the paper's parameters (m* = 1/2, k_n = eta_n = 1) e = exp(-pi) = 0.0432.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/Simulation.h"

namespace fj::dem {
namespace {

double analytic_restitution(double m_reduced, double kn, double eta_n) {
  const double g = eta_n / (2.0 * m_reduced);
  const double w0sq = kn / m_reduced;
  return std::exp(-std::numbers::pi * g / std::sqrt(w0sq - g * g));
}

// Two large disks approaching along x at relative speed v, from a gap of one step's travel.
double measured_restitution(double dt, double v) {
  SystemState s;
  s.particles.add(-0.5 - v * dt, 0.0, 1.0);
  s.particles.add(+0.5 + v * dt, 0.0, 1.0);
  s.particles.px = {+0.5 * v, -0.5 * v};  // masses are 1
  s.box.L = 20.0;
  s.dt = dt;
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {dt, 0.3, 1});
  const double contact_time = std::numbers::pi;  // pi / omega_d with omega_d = 1 here
  const auto steps = static_cast<std::uint64_t>(3.0 * contact_time / dt);
  bool touched = false;
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.step(/*measure=*/true);
    touched = touched || sim.sample().contacts > 0;
  }
  EXPECT_TRUE(touched);
  EXPECT_EQ(sim.sample().contacts, 0u) << "still in contact after three contact times";
  const Particles& p = sim.particles();
  return (p.px[1] / p.mass[1] - p.px[0] / p.mass[0]) / v;
}

TEST(Restitution, AnalyticValueForTheParametersOfThePaper) {
  const double e = analytic_restitution(0.5, 1.0, 1.0);
  EXPECT_NEAR(e, 0.043, 0.0005);  // the value the paper quotes
}

TEST(Restitution, HeadOnCollisionOfTwoLargeDisksWithinOnePercent) {
  const double e_exact = analytic_restitution(0.5, 1.0, 1.0);
  const double e = measured_restitution(1e-3, 1e-3);
  EXPECT_NEAR(e / e_exact, 1.0, 0.01) << "e = " << e << ", analytic " << e_exact;
}

// The leapfrog lags velocity-dependent forces by dt/2 and resolves contact onset and end only
// to a step: the deviation must shrink steadily with dt (by more than 2 for each factor 4 in
// dt; where the contact starts within a step adds scatter at a single dt), which shows it is
// discretisation and not a wrong law. (At the paper's dt = 0.05 the measured e is 0.036-0.040,
// depending on where contact starts within a step.)
TEST(Restitution, DeviationShrinksWithTheTimeStep) {
  const double e_exact = analytic_restitution(0.5, 1.0, 1.0);
  double previous = 1.0;
  for (double dt : {0.02, 0.005, 0.00125}) {
    const double err = std::fabs(measured_restitution(dt, 1e-3) / e_exact - 1.0);
    EXPECT_LT(err, previous / 2.0) << "dt = " << dt << ": deviation " << err << ", before "
                                   << previous;
    previous = err;
  }
}

}  // namespace
}  // namespace fj::dem
