// Issue 10, test 2: the affine part of the static modulus against the energy. Without friction,
// G_affine = (1/L^2) d^2 U / d gamma^2 of the engine's elastic energy under affine shear
// (x += gamma y and the Lees-Edwards strain), by central differences at two step sizes. The
// rattlers are taken out of the packing first, so that U and K see the same contacts.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "LinearTestStates.h"
#include "linear/ContactNetwork.h"
#include "linear/StiffnessMatrix.h"

namespace fj::linear {
namespace {

dem::SystemState without_rattlers(const dem::SystemState& s, const ContactNetwork& net) {
  dem::SystemState out = s;
  out.particles = dem::Particles{};
  for (std::uint32_t i : net.kept)
    out.particles.add(s.particles.x[i], s.particles.y[i], s.particles.diameter[i]);
  out.contacts.clear();
  for (const dem::Contact& c : s.contacts)
    if (net.kept_of[c.i] >= 0 && net.kept_of[c.j] >= 0)
      out.contacts.push_back({static_cast<std::uint32_t>(net.kept_of[c.i]),
                              static_cast<std::uint32_t>(net.kept_of[c.j]), c.delta});
  return out;
}

dem::SystemState sheared(dem::SystemState s, double g) {
  for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.x[i] += g * s.particles.y[i];
  s.box.strain += g;
  return s;
}

double energy(const dem::SystemState& s) {
  dem::Simulation sim(s, dem::ContactLaw{}, {}, {0.05, 0.3, 1});
  return sim.measure().elastic_normal;
}

TEST(AffineModulus, IsTheSecondStrainDerivativeOfTheEngineEnergy) {
  const dem::SystemState packing = testing::sheared_packing(200, 0.88, 0.0, 5);
  const dem::SystemState s =
      without_rattlers(packing, contact_network(packing, dem::ContactLaw{}));
  const ContactNetwork net = contact_network(s, dem::ContactLaw{});
  ASSERT_EQ(net.rattlers(), 0u);
  const StiffnessSystem sys = stiffness_system(net, dem::ContactLaw{});

  const double L = s.box.L, u0 = energy(s);
  const double steps[2] = {1e-4, 5e-5};  // below the strain at which a contact opens or closes
  double second[2];
  for (int k = 0; k < 2; ++k) {
    const double h = steps[k];
    second[k] = (energy(sheared(s, h)) - 2.0 * u0 + energy(sheared(s, -h))) / (h * h) / (L * L);
  }
  std::printf("%zu disks, %zu contacts: G_affine = %.10e, (1/L^2) d2U/dgamma2 = %.10e (h = 1e-4), "
              "%.10e (h = 5e-5)\n",
              s.particles.size(), net.contacts.size(), sys.affine_modulus, second[0], second[1]);
  EXPECT_GT(net.contacts.size(), 300u);
  EXPECT_NEAR(second[0], second[1], 1e-6 * std::fabs(second[1]));
  EXPECT_NEAR(sys.affine_modulus, second[1], 1e-7 * std::fabs(second[1]));
}

}  // namespace
}  // namespace fj::linear
