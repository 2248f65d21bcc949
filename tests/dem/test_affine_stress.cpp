// Test 4: frictionless affine shear of a packing. The contact shear stress equals the strain
// derivative of the elastic energy, sigma_xy = (1/L^2) dU/dgamma, by central differences.

#include <gtest/gtest.h>

#include <cmath>

#include "Packings.h"
#include "dem/Observables.h"

namespace fj::dem {
namespace {

// The state sheared affinely by dg: x += dg y, and the box strain with it.
SystemState sheared(SystemState s, double dg) {
  for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.x[i] += dg * s.particles.y[i];
  s.box.strain += dg;
  for (auto& v : {&s.particles.px, &s.particles.py, &s.particles.spin})
    std::fill(v->begin(), v->end(), 0.0);
  return s;
}

StepSample measured(const SystemState& s) {
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  return sim.measure();
}

TEST(AffineShear, ContactShearStressIsTheStrainDerivativeOfTheEnergy) {
  for (double base : {0.0, 0.25}) {
    const SystemState s = sheared(testing::packed(200, 0.9, 11, 2000), base);
    const double L = s.box.L, h = 1e-6;
    const StepSample at = measured(s);
    ASSERT_GT(at.contacts, 200u);
    const double dudg =
        (measured(sheared(s, h)).elastic_normal - measured(sheared(s, -h)).elastic_normal) /
        (2.0 * h);
    const StressTensor sigma = stress(at, L);
    EXPECT_NEAR(sigma.xy, dudg / (L * L), 1e-6 * std::fabs(sigma.xy) + 1e-12)
        << "base strain " << base;
    // Central forces: the virial is symmetric.
    EXPECT_NEAR(sigma.xy, sigma.yx, 1e-14);
    EXPECT_GT(sigma.pressure(), 0.0);
  }
}

}  // namespace
}  // namespace fj::dem
