// Test 9: relaxation from random placement at phi = 0.75 reaches T < T_th with no overlap
// above 1e-3 d0; and the protocol building blocks around it.

#include <gtest/gtest.h>

#include <cmath>

#include "dem/Observables.h"
#include "dem/RandomPlacement.h"
#include "dem/Relaxation.h"

namespace fj::dem {
namespace {

TEST(Relaxation, FromRandomPlacementAtPhiIReachesTheThresholdWithoutOverlaps) {
  Simulation sim(random_placement(100, 0.75, 4), ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  RelaxSettings settings;
  settings.criteria.temperature_threshold = 1e-8;
  settings.max_steps = 2'000'000;
  const RelaxResult r = relax(sim, settings);
  EXPECT_LT(r.temperature, 1e-8);
  EXPECT_LT(temperature(sim.measure(), 100), 1e-8);
  EXPECT_LT(max_overlap(sim.state()), 1e-3);
  EXPECT_NEAR(packing_fraction(sim), 0.75, 1e-12);
}

TEST(Relaxation, StepCapFailsNamingTheTemperatureReached) {
  Simulation sim(random_placement(100, 0.75, 4), ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  RelaxSettings settings;
  settings.max_steps = 50;
  try {
    relax(sim, settings);
    FAIL() << "expected RelaxationError";
  } catch (const RelaxationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("T = "), std::string::npos) << what;
    EXPECT_NE(what.find("50 steps"), std::string::npos) << what;
  }
}

TEST(Relaxation, MinimumTimeIsHonouredEvenWhenAlreadyCold) {
  SystemState s;
  s.particles.add(0.0, 0.0, 1.0);
  s.box.L = 5.0;
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  RelaxSettings settings;
  settings.min_time = 10.0;
  const RelaxResult r = relax(sim, settings);
  EXPECT_EQ(r.steps, 200u);
}

TEST(Compression, AffineStepScalesBoxAndPositionsAboutTheCentre) {
  SystemState s = random_placement(50, 0.5, 7);
  Simulation sim(s, ContactLaw{}, ShearProtocol{}, {0.05, 0.3, 1});
  const double L0 = sim.box().L, x0 = sim.particles().x[3], y0 = sim.particles().y[3];
  compress_to(sim, 0.5001);
  const double f = std::sqrt(0.5 / 0.5001);
  EXPECT_NEAR(packing_fraction(sim), 0.5001, 1e-14);
  EXPECT_NEAR(sim.box().L, L0 * f, 1e-12);
  EXPECT_NEAR(sim.particles().x[3], x0 * f, 1e-12);
  EXPECT_NEAR(sim.particles().y[3], y0 * f, 1e-12);
}

TEST(Placement, BidisperseFiftyFiftyWithTheMassesOfSpecOne) {
  const SystemState s = random_placement(1000, 0.75, 1);
  std::size_t large = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double d = s.particles.diameter[i];
    large += d == 1.0;
    EXPECT_TRUE(d == 1.0 || d == 1.0 / 1.4);
    EXPECT_DOUBLE_EQ(s.particles.mass[i], d * d);  // pi rho d^2 / 4, rho = 4 / pi
    EXPECT_DOUBLE_EQ(s.particles.inertia[i], d * d * d * d / 8.0);
  }
  EXPECT_EQ(large, 500u);
  EXPECT_NEAR(s.packing_fraction(), 0.75, 1e-12);
  const SystemState again = random_placement(1000, 0.75, 1);
  EXPECT_EQ(again.particles.x, s.particles.x) << "same seed, same packing";
}

}  // namespace
}  // namespace fj::dem
