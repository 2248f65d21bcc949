// The protocols of SPEC §4 on small systems: generate, compress, shear.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "dem/Observables.h"
#include "protocol/Compress.h"
#include "protocol/Generate.h"
#include "protocol/ShearRun.h"

namespace fj::protocol {
namespace {

GenerateSpec small_generate(std::uint64_t seed) {
  GenerateSpec g;
  g.n = 64;
  g.phi_initial = 0.75;
  g.seed = seed;
  g.relax.temperature_threshold = 1e-8;
  g.relax.max_steps = 2'000'000;
  g.integrator.threads = 1;
  return g;
}

TEST(Generate, RelaxedSpatiallyOrderedAndReproducible) {
  const dem::SystemState a = generate(small_generate(3));
  const dem::SystemState b = generate(small_generate(3));
  const dem::SystemState c = generate(small_generate(4));
  EXPECT_NEAR(a.packing_fraction(), 0.75, 1e-12);
  EXPECT_EQ(a.step, 0u);
  EXPECT_EQ(a.particles.x, b.particles.x) << "same seed, same state";
  EXPECT_NE(a.particles.x, c.particles.x);
  // Numbered by cell rows from the bottom: y rises (to within a cell) along the numbering.
  for (std::size_t i = 1; i < a.particles.size(); ++i)
    EXPECT_GE(a.particles.y[i], a.particles.y[i - 1] - 1.0 - 1e-12);
}

// The placement overlaps, so the relaxation's path, and the state it ends in, depend on the
// normal law it is given.
TEST(Generate, RelaxesWithTheNormalLawItIsGiven) {
  const dem::SystemState reference = generate(small_generate(3));
  GenerateSpec stiff = small_generate(3);
  stiff.kn = 2.0;
  GenerateSpec damped = small_generate(3);
  damped.eta_n = 0.5;
  EXPECT_NE(generate(stiff).particles.x, reference.particles.x);
  EXPECT_NE(generate(damped).particles.x, reference.particles.x);
}

TEST(Compress, SavesEveryRequestedPhiRelaxedAndOnTheGrid) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec;
  spec.law.mu = 0.1;
  spec.delta_phi = 2e-3;
  spec.save = {0.76, 0.75, 0.80};
  spec.relax.min_time = 5.0;
  spec.relax.max_steps = 2'000'000;
  spec.integrator.threads = 1;
  std::vector<double> phis;
  compress(start, spec, [&](double phi, const dem::SystemState& s) {
    phis.push_back(phi);
    EXPECT_NEAR(s.packing_fraction(), phi, 1e-12);
  });
  ASSERT_EQ(phis.size(), 3u);
  EXPECT_NEAR(phis[0], 0.75, 1e-12);
  EXPECT_NEAR(phis[1], 0.76, 1e-12);
  EXPECT_NEAR(phis[2], 0.80, 1e-12);
}

TEST(Compress, RejectsASavePhiOffTheGridBeforeAnyWork) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec;
  spec.delta_phi = 1e-3;
  spec.save = {0.7605};
  int calls = 0;
  EXPECT_THROW(compress(start, spec, [&](double, const dem::SystemState&) { ++calls; }),
               std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

TEST(Shear, RecordsCyclesAndAnElasticResponse) {
  // A jammed packing (random placement well above phi_c, relaxed): at small strain the shear
  // stress follows the strain, so sigma - sigma(0) correlates with gamma.
  dem::Simulation prep(dem::random_placement(200, 0.88, 2), dem::ContactLaw{},
                       dem::ShearProtocol{}, {0.05, 0.3, 1});
  prep.run(20000);
  ShearSpec spec;
  spec.law.mu = 0.1;
  spec.gamma0 = 1e-4;
  spec.omega = 0.01;
  spec.cycles = 2;
  spec.sample_every = 5;
  spec.integrator.threads = 1;
  const ShearRecord r = shear(prep.state(), spec);
  const double period_steps = 2.0 * std::numbers::pi / 0.01 / 0.05;
  EXPECT_EQ(r.steps_per_cycle, static_cast<std::uint64_t>(std::llround(period_steps)));
  const std::uint64_t steps = 2 * r.steps_per_cycle + 3 * 5 + 1;
  EXPECT_EQ(r.time.size(), (steps + 4) / 5);
  EXPECT_GE(r.time.back(), 2.0 * 2.0 * std::numbers::pi / 0.01);
  EXPECT_EQ(r.z.size(), 2u);
  EXPECT_EQ(r.time[0], 0.0);
  EXPECT_EQ(r.strain[0], 0.0);
  double sg = 0.0, gg = 0.0, s0 = r.shear_stress[0];
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    sg += (r.shear_stress[k] - s0) * r.strain[k];
    gg += r.strain[k] * r.strain[k];
    EXPECT_NEAR(r.strain[k], 1e-4 * (1.0 - std::cos(0.01 * r.time[k])), 1e-15);
  }
  EXPECT_GT(sg / gg, 0.01) << "a positive storage modulus";
  EXPECT_GT(r.z[1], 3.0);
  EXPECT_GT(r.pressure[0], 0.0);
}

}  // namespace
}  // namespace fj::protocol
