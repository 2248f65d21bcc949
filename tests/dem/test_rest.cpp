// The rule of rest (dem/Rest.h, docs/rest.md): the static net force of a network compared with
// its mean contact force, and relax() under it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dem/Observables.h"
#include "dem/Relaxation.h"
#include "dem/Random.h"
#include "dem/Rest.h"
#include "Packings.h"

namespace fj::dem {
namespace {

// An n x n square lattice of unit disks at spacing a < 1 (every disk pressed by four), each
// displaced by up to `jitter`.
SystemState square_crystal(int n, double a, double jitter, std::uint64_t seed) {
  SystemState s;
  s.box.L = n * a;
  Random rng(seed);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      s.particles.add(-0.5 * s.box.L + (i + 0.5) * a + jitter * (2 * rng.uniform() - 1),
                      -0.5 * s.box.L + (j + 0.5) * a + jitter * (2 * rng.uniform() - 1), 1.0);
  return s;
}

// The largest static net force on a disk over kn times the mean overlap, computed by the engine
// itself (compute_forces with every velocity set to zero): an independent check of measure_rest.
double engine_force_ratio(Simulation& sim) {
  Particles& p = sim.mutable_particles();
  std::fill(p.px.begin(), p.px.end(), 0.0);
  std::fill(p.py.begin(), p.py.end(), 0.0);
  std::fill(p.spin.begin(), p.spin.end(), 0.0);
  std::vector<double> fx, fy, torque;
  sim.compute_forces(fx, fy, torque);
  double worst = 0.0;
  for (std::size_t i = 0; i < fx.size(); ++i) worst = std::max(worst, std::hypot(fx[i], fy[i]));
  const SystemState s = sim.state();
  double overlap = 0.0;
  for (const Contact& c : s.contacts) {
    double dx = p.x[c.i] - p.x[c.j], dy = p.y[c.i] - p.y[c.j];
    s.box.minimum_image(dx, dy);
    overlap += 1.0 - std::hypot(dx, dy);
  }
  return worst / (sim.law().kn * overlap / static_cast<double>(s.contacts.size()));
}

RelaxSettings rest_rule(double tolerance) {
  RelaxSettings r;
  r.mechanical_rest = true;
  r.criteria.force_tolerance = tolerance;
  r.max_steps = 2'000'000;
  return r;
}

TEST(Rest, PerfectCrystalIsBalancedWithTheExactMeanForce) {
  const SystemState s = Simulation(square_crystal(6, 0.98, 0.0, 1), ContactLaw{}).state();
  ASSERT_EQ(s.contacts.size(), 72u);
  const RestMeasure m = measure_rest(s, testing::friction(0.5));
  EXPECT_EQ(m.network, 36u);
  EXPECT_NEAR(m.mean_contact_force, 0.02, 1e-12);  // kn xi, xi = 1 - 0.98
  EXPECT_LT(m.force_ratio, 1e-10);
  // P = (1/2A) sum r F_n over the 72 contacts.
  EXPECT_NEAR(m.pressure, 72 * 0.98 * 0.02 / (2 * s.box.area()), 1e-12);
  EXPECT_EQ(classify(m, {}), RestClass::kBalanced);
}

TEST(Rest, PerturbedCrystalRelaxesToForceBalanceWithinTheTolerance) {
  for (double mu : {0.3, 1.0}) {
    Simulation sim(square_crystal(6, 0.98, 2e-3, 7), testing::friction(mu), ShearProtocol{},
                   {0.05, 0.3, 1});
    const double before = measure_rest(sim.state(), sim.law()).force_ratio;
    ASSERT_GT(before, 1e-2) << "the jitter must unbalance the crystal";
    const RelaxResult r = relax(sim, rest_rule(1e-3));
    EXPECT_EQ(r.rest_class, RestClass::kBalanced) << "mu = " << mu;
    EXPECT_LE(r.rest.force_ratio, 1e-3);
    EXPECT_LE(engine_force_ratio(sim), 1.5e-3) << "mu = " << mu;
  }
}

TEST(Rest, CreepingPackingAfterAnAffineStepIsNotAtRest) {
  // A jammed packing at rest, compressed by 2e-3 and run 2 tau: cold enough for the cold rule
  // at T_th = 1e-6, but its static forces are not balanced to the default tolerance.
  Simulation sim(testing::packed(200, 0.86, 3, 20000), testing::friction(0.1), ShearProtocol{},
                 {0.05, 0.3, 1});
  relax(sim, rest_rule(1e-4));
  compress_to(sim, packing_fraction(sim) + 2e-3);
  sim.run(40);
  const RestMeasure creeping = measure_rest(sim.state(), sim.law());
  const RestCriteria defaults{1e-6, 1e-3, 1e-8};
  EXPECT_LT(creeping.temperature, defaults.temperature_threshold);
  EXPECT_GT(creeping.force_ratio, 1e-3);
  EXPECT_EQ(classify(creeping, defaults), RestClass::kMoving);
  // The rule of rest goes on until the forces balance.
  RelaxSettings settings = rest_rule(1e-3);
  settings.criteria.temperature_threshold = 1e-6;
  const RelaxResult r = relax(sim, settings);
  EXPECT_EQ(r.rest_class, RestClass::kBalanced);
  EXPECT_LE(r.rest.force_ratio, 1e-3);
  EXPECT_GT(r.steps, 20u) << "more than one test";
}

TEST(Rest, UnjammedStepEndsAtTheFirstTest) {
  // Disks apart and at rest, compressed a little: nothing to wait for.
  Simulation sim(square_crystal(6, 1.5, 0.0, 1), testing::friction(0.5), ShearProtocol{},
                 {0.05, 0.3, 1});
  compress_to(sim, packing_fraction(sim) * 1.001);
  RelaxSettings settings = rest_rule(1e-3);
  settings.min_time = 1.0;
  const RelaxResult r = relax(sim, settings);
  EXPECT_EQ(r.rest_class, RestClass::kUnjammed);
  EXPECT_EQ(r.steps, 20u) << "min_time (20 steps), then one test";
}

TEST(Rest, AnOverlappingPairIsUnjammedOnceApart) {
  SystemState s;
  s.box.L = 10.0;
  s.particles.add(0.0, 0.0, 1.0);
  s.particles.add(0.9, 0.0, 1.0);
  Simulation sim(s, testing::friction(0.5), ShearProtocol{}, {0.05, 0.3, 1});
  const RestMeasure pressed = measure_rest(sim.state(), sim.law());
  EXPECT_EQ(pressed.network, 0u) << "two disks make no network";
  EXPECT_EQ(classify(pressed, {1.0, 1e-3, 1e-7}), RestClass::kMoving) << "but they push apart";
  const RelaxResult r = relax(sim, rest_rule(1e-3));
  EXPECT_EQ(r.rest_class, RestClass::kUnjammed);
  EXPECT_LT(r.rest.pressure, 1e-7);
}

TEST(Rest, ClassifyNeedsColdThenBalanceOrAFloor) {
  RestMeasure m;
  m.temperature = 1e-9;
  m.pressure = 1e-4;
  m.network = 10;
  m.force_ratio = 5e-3;
  const RestCriteria c{1e-8, 1e-2, 1e-7};
  EXPECT_EQ(classify(m, c), RestClass::kBalanced);
  m.force_ratio = 2e-2;
  EXPECT_EQ(classify(m, c), RestClass::kMoving);
  m.pressure = 5e-8;
  EXPECT_EQ(classify(m, c), RestClass::kUnjammed);
  m.temperature = 2e-8;
  EXPECT_EQ(classify(m, c), RestClass::kMoving) << "warm is never at rest";
}

TEST(Rest, StepCapNamesTheForceRatio) {
  Simulation sim(testing::packed(200, 0.86, 3, 2000), testing::friction(0.1), ShearProtocol{},
                 {0.05, 0.3, 1});
  RelaxSettings settings = rest_rule(1e-12);
  settings.max_steps = 3000;
  try {
    relax(sim, settings);
    FAIL() << "expected RelaxationError";
  } catch (const RelaxationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("static force ratio"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace fj::dem
