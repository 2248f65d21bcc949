// Test 3: Lees-Edwards images. A pair straddling the sheared y face is separated through the
// image shifted by gamma L; a particle crossing a y face keeps its peculiar momentum and is
// shifted by -gamma L in x.

#include <gtest/gtest.h>

#include <cmath>

#include "dem/Box.h"
#include "dem/Simulation.h"

namespace fj::dem {
namespace {

double wrap_periodic(double v, double L) { return v - L * std::floor(v / L + 0.5); }

TEST(LeesEdwards, PairAcrossTheYFaceAtAnyStrain) {
  const double L = 10.0;
  for (double gamma : {0.0, 0.13, 0.5, 0.77, 1.7, -0.4, -2.25}) {
    Box box{L, gamma};
    const double xi = 1.3, yi = 0.5 * L - 0.2;   // near the top face
    const double xj = -2.1, yj = -0.5 * L + 0.3;  // near the bottom face
    double dx = xi - xj, dy = yi - yj;
    box.minimum_image(dx, dy);
    // j's image above the top face sits at (xj + gamma L, yj + L).
    EXPECT_NEAR(dy, yi - (yj + L), 1e-12) << "gamma " << gamma;
    EXPECT_NEAR(dx, wrap_periodic(xi - (xj + gamma * L), L), 1e-12) << "gamma " << gamma;
  }
}

TEST(LeesEdwards, ContactThroughTheShiftedImageRepels) {
  const double L = 10.0, gamma = 0.37;
  SystemState s;
  s.box = {L, gamma};
  // Place j so that its image above the top face is at r_i - (0.3, -0.8)... i.e. r_i - r_j' = (0.3, -0.8).
  const double xi = 0.4, yi = 0.5 * L - 0.1;
  const double x_image = xi - 0.3, y_image = yi + 0.8;  // above the top face
  s.particles.add(xi, yi, 1.0);
  s.particles.add(wrap_periodic(x_image - gamma * L, L), y_image - L, 1.0);
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});  // fixed strain
  std::vector<double> fx, fy, torque;
  sim.compute_forces(fx, fy, torque);
  const double r = std::hypot(0.3, -0.8), f = 1.0 - r;  // kn xi
  EXPECT_NEAR(fx[0], f * 0.3 / r, 1e-12);
  EXPECT_NEAR(fy[0], f * -0.8 / r, 1e-12);
  EXPECT_EQ(fx[1], -fx[0]);
  EXPECT_EQ(fy[1], -fy[0]);
}

TEST(LeesEdwards, CrossingTheTopFaceKeepsPeculiarMomentumAndShiftsByGammaL) {
  const double L = 10.0, gamma = 0.3;
  SystemState s;
  s.box = {L, gamma};
  s.particles.add(1.0, 0.5 * L - 0.01, 1.0);
  s.particles.px = {0.02};
  s.particles.py = {0.1};  // mass 1: moves up at 0.1
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  const Particles& p = sim.particles();
  double x = p.x[0], y = p.y[0];
  bool crossed = false;
  for (int n = 0; n < 10; ++n) {
    sim.step();
    const double x_free = x + 0.05 * 0.02, y_free = y + 0.05 * 0.1;
    if (y_free >= 0.5 * L) {
      crossed = true;
      EXPECT_NEAR(p.y[0], y_free - L, 1e-12);
      EXPECT_NEAR(p.x[0], wrap_periodic(x_free - gamma * L, L), 1e-12);
    }
    EXPECT_EQ(p.px[0], 0.02);
    EXPECT_EQ(p.py[0], 0.1);
    x = p.x[0];
    y = p.y[0];
  }
  EXPECT_TRUE(crossed);
}

TEST(LeesEdwards, CrossingTheBottomFaceShiftsTheOtherWay) {
  const double L = 10.0, gamma = 0.3;
  SystemState s;
  s.box = {L, gamma};
  s.particles.add(-4.9, -0.5 * L + 0.01, 1.0);
  s.particles.py = {-0.1};
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  sim.run(3);
  const Particles& p = sim.particles();
  EXPECT_NEAR(p.y[0], -0.5 * L + 0.01 - 3 * 0.05 * 0.1 + L, 1e-12);
  EXPECT_NEAR(p.x[0], wrap_periodic(-4.9 + gamma * L, L), 1e-12);
  EXPECT_EQ(p.py[0], -0.1);
}

}  // namespace
}  // namespace fj::dem
