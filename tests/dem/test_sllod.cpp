// Test 5: a uniformly sheared configuration without contacts stays homogeneous under SLLOD:
// peculiar momenta stay exactly zero and positions follow the affine map, across the
// Lees-Edwards faces too.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/Observables.h"
#include "dem/Simulation.h"

namespace fj::dem {
namespace {

TEST(Sllod, ContactFreeShearStaysAffineWithoutPeculiarVelocities) {
  const double L = 30.0;
  SystemState s;
  s.box.L = L;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) s.particles.add(-15.0 + 3.0 * a + 0.7, -15.0 + 3.0 * b + 1.1, 0.7);
  const SystemState start = s;
  const ShearProtocol shear{0.8, 0.01};  // large strain: every row crosses the faces
  Simulation sim(s, ContactLaw{}, shear, {0.05, 0.3, 1});
  const auto period = static_cast<std::uint64_t>(2.0 * std::numbers::pi / 0.01 / 0.05);
  for (std::uint64_t n = 0; n < period; n += 500) {
    sim.run(500);
    const Particles& p = sim.particles();
    const double gamma = sim.box().strain;
    EXPECT_EQ(sim.sample().kinetic_translational, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p.px[i], 0.0);
      ASSERT_EQ(p.py[i], 0.0);
      ASSERT_EQ(p.spin[i], 0.0);
      // Affine image of the start position, compared through the sheared periodic box.
      double dx = p.x[i] - (start.particles.x[i] + gamma * start.particles.y[i]);
      double dy = p.y[i] - start.particles.y[i];
      sim.box().minimum_image(dx, dy);
      ASSERT_NEAR(std::hypot(dx, dy), 0.0, 1e-10) << "particle " << i << " at strain " << gamma;
    }
  }
  EXPECT_EQ(sim.measure().contacts, 0u);
}

}  // namespace
}  // namespace fj::dem
