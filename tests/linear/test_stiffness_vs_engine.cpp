// Issue 10, test 1: the stiffness matrix against the engine. On a relaxed packing of 200 disks
// (mu = 0, and mu = 0.1 with tangential springs and contacts at the Coulomb limit), a random
// small displacement and rotation q is applied through the engine's own step (velocities eps u /
// dt, spins eps theta / dt, no dashpots, masses so large that the kick does not move the disks),
// so that the engine advances every delta as it always does. The change of the engine's forces
// and torques must equal -K q eps to O(eps^2): the error falls by 4 when eps halves.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "LinearTestStates.h"
#include "linear/ContactNetwork.h"
#include "linear/StiffnessMatrix.h"

namespace fj::linear {
namespace {

struct Forces {
  std::vector<double> fx, fy, torque;
};

// A displacement and rotation per disk.
struct Motion {
  explicit Motion(std::size_t n) : ux(n, 0.0), uy(n, 0.0), theta(n, 0.0) {}
  std::vector<double> ux, uy, theta;
};

constexpr double kHeavy = 1e20;  // mass and inertia factor: the kick moves a disk by ~1e-25

// The engine's forces and torques after one step that moves disk i by eps (ux_i, uy_i) and turns
// it by eps theta_i.
Forces engine_forces_after(const dem::SystemState& s, dem::ContactLaw law, const Motion& q,
                           double eps) {
  law.eta_n = law.eta_t = 0.0;
  dem::SystemState m = s;
  dem::Particles& p = m.particles;
  const double dt = 0.05;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.mass[i] *= kHeavy;
    p.inertia[i] *= kHeavy;
    p.px[i] = p.mass[i] * eps * q.ux[i] / dt;
    p.py[i] = p.mass[i] * eps * q.uy[i] / dt;
    p.spin[i] = eps * q.theta[i] / dt;
  }
  dem::Simulation sim(m, law, {}, {dt, 0.3, 1});
  sim.step();
  Forces f;
  sim.compute_forces(f.fx, f.fy, f.torque);
  return f;
}

struct Comparison {
  double error = 0.0;   // max |engine dF - (-K q eps)| over the compared rows
  double scale = 0.0;   // max |K q eps|
  std::size_t rows = 0;
};

Comparison compare(const dem::SystemState& s, const dem::ContactLaw& law, double eps,
                   std::uint64_t seed, std::size_t* sliding = nullptr) {
  const ContactNetwork net = contact_network(s, law);
  if (sliding) *sliding = net.sliding;
  EXPECT_EQ(net.restuck, 0u) << "the engine has no re-stuck contacts: choose another packing";
  const StiffnessSystem sys = stiffness_system(net, law);
  const std::size_t n = s.particles.size(), per = net.dof_per_disk();

  // A random q on the kept disks; the pinned translation and the rattlers stay.
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Motion motion(n);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(sys.K.cols());
  for (std::size_t a = 0; a < net.kept.size(); ++a) {
    const std::uint32_t i = net.kept[a];
    double* const dof[3] = {&motion.ux[i], &motion.uy[i], &motion.theta[i]};
    for (std::size_t d = 0; d < per; ++d) {
      const std::ptrdiff_t k = unknown_of(net, a, d);
      if (k < 0) continue;
      *dof[d] = uniform(rng);
      q[k] = *dof[d];
    }
  }
  const Forces base = engine_forces_after(s, law, motion, 0.0);
  const Forces moved = engine_forces_after(s, law, motion, eps);
  const Eigen::VectorXd predicted = -(sys.K * q) * eps;

  // Disks touching a rattler feel its contact, which K leaves out: not compared.
  std::vector<bool> touches_rattler(n, false);
  for (const dem::Contact& c : s.contacts)
    if (net.kept_of[c.i] < 0 || net.kept_of[c.j] < 0) touches_rattler[c.i] = touches_rattler[c.j] = true;
  Comparison out;
  for (std::size_t a = 0; a < net.kept.size(); ++a) {
    const std::uint32_t i = net.kept[a];
    if (touches_rattler[i]) continue;
    const double engine[3] = {moved.fx[i] - base.fx[i], moved.fy[i] - base.fy[i],
                              moved.torque[i] - base.torque[i]};
    for (std::size_t d = 0; d < per; ++d) {
      const std::ptrdiff_t k = unknown_of(net, a, d);
      if (k < 0) continue;
      out.error = std::max(out.error, std::fabs(engine[d] - predicted[k]));
      out.scale = std::max(out.scale, std::fabs(predicted[k]));
      ++out.rows;
    }
  }
  return out;
}

void check_against_engine(double mu, std::uint64_t seed) {
  const dem::SystemState s = testing::sheared_packing(200, 0.88, mu, seed);
  const dem::ContactLaw law = testing::law_with(mu);
  if (mu > 0.0) {
    std::size_t loaded = 0;
    for (const dem::Contact& c : s.contacts) loaded += std::fabs(c.delta) > 1e-6 ? 1 : 0;
    EXPECT_GT(loaded, s.contacts.size() / 2) << "most contacts carry a tangential force";
  }
  // eps stays below every contact's distance to the Coulomb limit, so that no contact changes
  // between stick and slip (a change of |k_t delta| - mu k_n xi by at most ~4 eps per unit q).
  double margin = 1.0;
  for (const dem::Contact& c : s.contacts) {
    double dx = s.particles.x[c.i] - s.particles.x[c.j], dy = s.particles.y[c.i] - s.particles.y[c.j];
    s.box.minimum_image(dx, dy);
    const double xi = 0.5 * (s.particles.diameter[c.i] + s.particles.diameter[c.j]) -
                      std::sqrt(dx * dx + dy * dy);
    if (mu > 0.0) margin = std::min(margin, std::fabs(std::fabs(law.kt * c.delta) - mu * law.kn * xi));
  }
  const double eps = std::min(1e-6, margin / 8.0);
  std::size_t sliding = 0;
  const Comparison big = compare(s, law, eps, seed, &sliding);
  const Comparison half = compare(s, law, eps / 2, seed);
  std::printf("mu = %g: %zu contacts (%zu at the Coulomb limit), %zu rows compared; "
              "max |K q eps + dF_engine| / max |K q eps| = %.3e at eps = %g, %.3e at eps = %g, "
              "ratio %.2f\n",
              mu, s.contacts.size(), sliding, big.rows, big.error / big.scale, eps,
              half.error / half.scale, eps / 2, big.error / half.error);
  EXPECT_GT(big.rows, 180 * (mu > 0.0 ? 3 : 2)) << "most of the 200 disks' rows are compared";
  EXPECT_LT(big.error, 1e-4 * big.scale) << "first order agrees";
  // Second order: halving eps quarters the error (3..5 allows for the rounding floor).
  EXPECT_GT(big.error / half.error, 3.0);
  EXPECT_LT(big.error / half.error, 5.0);
  if (mu > 0.0) {
    EXPECT_GT(sliding, 0u) << "the sliding rows are exercised";
  }
}

TEST(StiffnessMatrix, EqualsTheEngineForceChangeFrictionless) { check_against_engine(0.0, 3); }
TEST(StiffnessMatrix, EqualsTheEngineForceChangeWithFriction) { check_against_engine(0.1, 3); }

}  // namespace
}  // namespace fj::linear
