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

// Two equal disks of diameter d approaching along x at relative speed v, from a gap of one
// step's travel, under `law`; their restitution coefficient measured after three contact times.
double measured_restitution(double dt, double v, double d = 1.0, const ContactLaw& law = {}) {
  SystemState s;
  s.particles.add(-0.5 * d - v * dt, 0.0, d);
  s.particles.add(+0.5 * d + v * dt, 0.0, d);
  const double m = s.particles.mass[0], m_reduced = 0.5 * m;
  s.particles.px = {+0.5 * v * m, -0.5 * v * m};
  s.box.L = 20.0;
  s.dt = dt;
  Simulation sim(s, law, ShearProtocol{}, {dt, 0.3, 1});
  const double g = law.eta_n / (2.0 * m_reduced), w0sq = law.kn / m_reduced;
  const double contact_time = std::numbers::pi / std::sqrt(w0sq - g * g);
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

// The formula the engine is held to, checked on its own: the relative coordinate of the pair,
// m* x'' = -k_n x - eta_n x' while x < 0 (overlap), integrated by classical RK4 with tiny steps
// from x = 0, x' = -1 until x = 0 again; e = x'(end) / 1. For the paper's parameters and for a
// lighter, more damped pair.
double integrated_restitution(double m_reduced, double kn, double eta_n) {
  const auto accel = [&](double x, double v) { return (-kn * x - eta_n * v) / m_reduced; };
  double x = 0.0, v = -1.0;
  const double h = 1e-5;
  for (int k = 0; k < 100'000'000; ++k) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (k > 0 && x_new >= 0.0) return v + (v_new - v) * (-x / (x_new - x));  // x = 0 between
    x = x_new;
    v = v_new;
  }
  return NAN;
}

// The engine against an independent integration of the pair's equation of motion (and the
// formula against both), for a lighter pair on a stiffer, less damped spring: two disks of mass
// 1/2 (m* = 1/4), k_n = 2, eta_n = 1/2, so g = 1, w0^2 = 8 and e = exp(-pi / sqrt 7) = 0.305.
TEST(Restitution, TheEngineMatchesAnIndependentIntegrationOfAnotherPair) {
  ContactLaw law;
  law.kn = 2.0;
  law.eta_n = 0.5;
  const double d = std::sqrt(0.5);  // mass pi rho d^2 / 4 = d^2 = 1/2 (SPEC §1)
  const double integrated = integrated_restitution(0.25, law.kn, law.eta_n);
  EXPECT_NEAR(analytic_restitution(0.25, law.kn, law.eta_n), integrated, 1e-6);
  const double e = measured_restitution(1e-3, 1e-3, d, law);
  EXPECT_NEAR(e / integrated, 1.0, 0.01) << "engine e = " << e << ", integrated " << integrated;
  EXPECT_NEAR(analytic_restitution(0.5, 1.0, 1.0), integrated_restitution(0.5, 1.0, 1.0), 1e-6);
  EXPECT_NEAR(analytic_restitution(0.5, 1.0, 1.0), 0.043, 0.0005);  // the value the paper quotes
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
