// Test 2: one contact pushed sideways. The tangential spring restores (SPEC §2 sign fix),
// reaches the Coulomb limit mu kn xi exactly, stays frozen while slipping, and both torques
// have the sign -(d/2) F_t; momenta are conserved.

#include <gtest/gtest.h>

#include <cmath>

#include "Packings.h"
#include "dem/ContactLaw.h"
#include "dem/Simulation.h"

namespace fj::dem {
namespace {

// The law alone: constant sliding velocity vt > 0 at fixed overlap.
TEST(SingleContact, LawRestoresThenSlipsAtTheCoulombLimitWithFrozenSpring) {
  ContactLaw law = testing::friction(0.5);
  const double xi = 0.01, vt = 1e-4, dt = 0.05, limit = law.mu * law.kn * xi;
  double delta = 0.0;
  bool slipped = false;
  int stuck_steps = 0;
  double delta_at_slip = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const double before = delta;
    const ContactForce f = evaluate(law, xi, 0.0, vt, delta, dt);
    const double trial = -(law.kt * before + law.eta_t * vt);  // tested with the old delta
    if (!f.sliding) {
      ASSERT_FALSE(slipped) << "stuck again at constant drive, step " << n;
      EXPECT_EQ(f.ft, trial);
      EXPECT_LT(f.ft, 0.0) << "the spring must pull back against the displacement";
      EXPECT_EQ(delta, before + vt * dt) << "delta integrates v_t while stuck";
      ++stuck_steps;
    } else {
      if (!slipped) delta_at_slip = before;
      slipped = true;
      EXPECT_GE(std::fabs(trial), limit);
      EXPECT_EQ(f.ft, -limit) << "slip force is exactly mu kn xi, opposing";
      EXPECT_EQ(delta, delta_at_slip) << "delta frozen while slipping";
    }
  }
  ASSERT_TRUE(slipped);
  // Slip starts at the first step where kt delta + eta_t vt >= mu kn xi.
  const double expected_stuck = std::ceil((limit - law.eta_t * vt) / (law.kt * vt * dt));
  EXPECT_NEAR(stuck_steps, expected_stuck, 1.0);
  EXPECT_GE(law.kt * delta_at_slip + law.eta_t * vt, limit);
}

TEST(SingleContact, ReversedDriveSticksAgain) {
  ContactLaw law = testing::friction(0.5);
  const double xi = 0.01, dt = 0.05;
  double delta = 0.0;
  for (int n = 0; n < 2000; ++n) evaluate(law, xi, 0.0, 1e-4, delta, dt);
  const double frozen = delta;
  const ContactForce back = evaluate(law, xi, 0.0, -1e-4, delta, dt);
  EXPECT_FALSE(back.sliding) << "the frozen spring is below the limit once the drive reverses";
  EXPECT_EQ(delta, frozen - 1e-4 * dt);
}

TEST(SingleContact, RescaleRuleParksTheSpringAtTheLimit) {
  ContactLaw law = testing::friction(0.5, TangentialRule::kRescale);
  const double xi = 0.01, vt = 1e-4, dt = 0.05;
  double delta = 0.0;
  ContactForce f{};
  for (int n = 0; n < 3000; ++n) f = evaluate(law, xi, 0.0, vt, delta, dt);
  ASSERT_TRUE(f.sliding);
  EXPECT_DOUBLE_EQ(-(law.kt * delta + law.eta_t * vt), f.ft);
  EXPECT_EQ(f.ft, -law.mu * law.kn * xi);
}

TEST(SingleContact, FrictionlessHasNoTangentialForce) {
  ContactLaw law;  // mu = 0
  double delta = 0.0;
  const ContactForce f = evaluate(law, 0.01, 0.0, 1.0, delta, 0.05);
  EXPECT_EQ(f.ft, 0.0);
  EXPECT_FALSE(f.sliding);
  EXPECT_EQ(delta, 0.0);
}

// Through the engine: disk 0 at +x, disk 1 at -x, overlap 0.01, n = +x, t = +y. Disk 0 is
// driven clockwise (w0 = -W), so its surface at the contact moves +y: v_t = r0 W > 0.
class DrivenContact : public ::testing::Test {
 protected:
  static constexpr double kW = 2e-4, kXi = 0.01;
  SystemState two_disks() const {
    SystemState s;
    s.particles.add(+0.5 * (1.0 - kXi), 0.0, 1.0);
    s.particles.add(-0.5 * (1.0 - kXi), 0.0, 1.0);
    s.box.L = 20.0;
    return s;
  }
  static void drive(Simulation& sim, const SystemState& start) {
    Particles& p = sim.mutable_particles();
    p.x = start.particles.x;
    p.y = start.particles.y;
    p.px = {0.0, 0.0};
    p.py = {0.0, 0.0};
    p.spin = {-kW, 0.0};
  }
};

TEST_F(DrivenContact, RestoringForceCoulombLimitFrozenHistoryAndTorqueSigns) {
  const SystemState start = two_disks();
  const ContactLaw law = testing::friction(0.5);
  Simulation sim(start, law, ShearProtocol{}, {0.05, 0.3, 1});
  // The engine's overlap is d_ij - |x0 - x1| in floating point, not exactly kXi.
  const double xi = 1.0 - (start.particles.x[0] - start.particles.x[1]);
  const double limit = law.mu * law.kn * xi, vt = 0.5 * kW;
  std::vector<double> fx, fy, torque;
  bool slipping = false;
  double frozen = 0.0;
  for (int n = 0; n < 3000; ++n) {
    drive(sim, start);
    sim.compute_forces(fx, fy, torque);
    const double delta = sim.neighbours().delta[0];
    const double ft = fy[0];  // force on disk 0 along t = +y
    EXPECT_EQ(fy[1], -fy[0]);
    // Both torques are -(d/2) F_t: the same sign, in the ratio of the radii.
    EXPECT_EQ(torque[0], -0.5 * ft);
    EXPECT_EQ(torque[1], -0.5 * ft);
    sim.step(true);
    if (sim.sample().sliding == 0) {
      ASSERT_FALSE(slipping);
      EXPECT_EQ(ft, -(law.kt * delta + law.eta_t * vt));
      EXPECT_LE(ft, 0.0) << "stuck contact pulls disk 0 back against its surface motion";
      EXPECT_GT(torque[0], 0.0) << "and opposes the clockwise drive";
      EXPECT_EQ(sim.neighbours().delta[0], delta + vt * 0.05);
    } else {
      if (!slipping) frozen = delta;
      slipping = true;
      EXPECT_EQ(ft, -limit) << "at the Coulomb limit F_t = mu kn xi exactly";
      EXPECT_EQ(sim.neighbours().delta[0], frozen) << "delta frozen while slipping";
    }
  }
  EXPECT_TRUE(slipping);
}

// Free dynamics of one frictional contact: total momentum is conserved to rounding. The
// angular momentum L = sum x p_y - y p_x + I w changes, per step, by exactly -dt xi F_t: the
// torque lever arm of SPEC §2 is d_i/2, not the distance to the contact point, so the two
// arms add up to d_ij = r + xi instead of r. That defect is O(xi/d) of the tangential torque;
// it vanishes without friction.
double angular_momentum(const Particles& p) {
  double l = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    l += p.x[i] * p.py[i] - p.y[i] * p.px[i] + p.inertia[i] * p.spin[i];
  return l;
}

void check_momenta(double mu) {
  SystemState s;
  s.particles.add(0.2, 0.1, 1.0);
  s.particles.add(-0.55, -0.3, 1.0 / 1.4);
  s.particles.px = {-0.02, 0.015};
  s.particles.py = {0.01, -0.03};
  s.particles.spin = {0.05, -0.02};
  s.box.L = 20.0;
  Simulation sim(s, testing::friction(mu), ShearProtocol{}, {0.05, 0.3, 1});
  const Particles& p = sim.particles();
  const double px0 = p.px[0] + p.px[1], py0 = p.py[0] + p.py[1];
  const double l0 = angular_momentum(p);
  double l_expected = l0;
  std::vector<double> fx, fy, torque;
  int in_contact = 0;
  for (int n = 0; n < 400; ++n) {
    sim.compute_forces(fx, fy, torque);
    const double ft = -torque[0] / 0.5;  // T_0 = -(d_0/2) F_t with d_0 = 1
    double dx = p.x[0] - p.x[1], dy = p.y[0] - p.y[1];
    const double xi = 0.5 * (1.0 + 1.0 / 1.4) - std::sqrt(dx * dx + dy * dy);
    if (xi > 0.0) {
      ++in_contact;
      l_expected += -0.05 * xi * ft;
    }
    sim.step();
  }
  EXPECT_GT(in_contact, 10);
  EXPECT_NEAR(p.px[0] + p.px[1], px0, 1e-15);
  EXPECT_NEAR(p.py[0] + p.py[1], py0, 1e-15);
  EXPECT_NEAR(angular_momentum(p), l_expected, 1e-15);
  if (mu > 0.0) {
    EXPECT_GT(std::fabs(l_expected - l0), 1e-12) << "the lever-arm term is really exercised";
  } else {
    EXPECT_EQ(l_expected, l0);
  }
}

TEST(SingleContact, MomentaConservedWithFriction) { check_momenta(0.5); }
TEST(SingleContact, MomentaConservedWithoutFriction) { check_momenta(0.0); }

}  // namespace
}  // namespace fj::dem
