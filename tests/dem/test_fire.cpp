// Relaxation by FIRE (dem/Fire.h, Simulation::fire, relax() with RelaxMethod::kFire;
// docs/rest.md, "Relaxation by FIRE"): analytic end states, the springs along the path, the
// rule of rest as its stopping test, its errors, and determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem/Observables.h"
#include "dem/Random.h"
#include "dem/Relaxation.h"
#include "dem/Rest.h"
#include "Packings.h"

namespace fj::dem {
namespace {

RelaxSettings fire_rule(double tolerance, double floor = 1e-8) {
  RelaxSettings r;
  r.method = RelaxMethod::kFire;
  r.mechanical_rest = true;
  r.criteria.force_tolerance = tolerance;
  r.criteria.pressure_floor = floor;
  r.max_steps = 2'000'000;
  return r;
}

IntegratorSettings one_thread() { return {0.05, 0.3, 1}; }

bool momenta_zero(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.px[i] != 0.0 || p.py[i] != 0.0 || p.spin[i] != 0.0) return false;
  return true;
}

TEST(Fire, TwoOverlappingDisksEndAtContactWithThePressureBelowTheFloor) {
  SystemState s;
  s.box.L = 10.0;
  s.particles.add(0.0, 0.0, 1.0);
  s.particles.add(0.8, 0.1, 1.0);
  Simulation sim(s, testing::friction(0.5), ShearProtocol{}, one_thread());
  const RelaxResult r = relax(sim, fire_rule(1e-3, 1e-8));
  EXPECT_EQ(r.rest_class, RestClass::kUnjammed);
  EXPECT_LT(r.rest.pressure, 1e-8);
  const Particles& p = sim.particles();
  const double gap = std::hypot(p.x[1] - p.x[0], p.y[1] - p.y[0]) - 1.0;
  // P = r kn xi / (2 L^2) < 1e-8 with L = 10: at most 2e-6 of overlap left, and no flight apart.
  EXPECT_GT(gap, -2e-6);
  EXPECT_LT(gap, 0.05) << "FIRE stops them, it does not fling them apart";
  EXPECT_TRUE(momenta_zero(p)) << "a minimiser leaves its state at rest";
  EXPECT_EQ(r.temperature, 0.0);
}

// n x m disks of diameter 1 on a triangular lattice filling the square box of side L (rows
// L / m apart, disks L / n apart in a row, odd rows shifted by half of that), each displaced by
// up to `jitter`. With n / m near sqrt(3) / 2 the lattice is nearly equilateral; it is the
// energy minimum by symmetry whatever the two spacings.
SystemState triangular_crystal(int n, int m, double L, double jitter, std::uint64_t seed) {
  SystemState s;
  s.box.L = L;
  Random rng(seed);
  const double ax = L / n, ay = L / m;
  for (int row = 0; row < m; ++row)
    for (int k = 0; k < n; ++k)
      s.particles.add(-0.5 * L + (k + 0.25 + 0.5 * (row % 2)) * ax + jitter * (2 * rng.uniform() - 1),
                      -0.5 * L + (row + 0.5) * ay + jitter * (2 * rng.uniform() - 1), 1.0);
  return s;
}

TEST(Fire, ACompressedFrictionlessTriangularCrystalEndsAtItsAnalyticPressure) {
  const int n = 14, m = 16;  // an even number of rows; 16 sqrt(3) / 2 = 13.9: nearly equilateral
  const double L = 13.7;     // bonds 0.979 along a row, 0.986 on the diagonals
  Simulation sim(triangular_crystal(n, m, L, 0.01, 3), ContactLaw{}, ShearProtocol{}, one_thread());
  const RelaxResult r = relax(sim, fire_rule(1e-9));
  ASSERT_EQ(r.rest_class, RestClass::kBalanced);
  // The perfect lattice: per disk one bond along the row (length ax) and two diagonal ones
  // (length sqrt(ax^2 / 4 + ay^2)); P = (1 / 2 L^2) sum over bonds r kn (1 - r).
  const double ax = L / n, ay = L / m, diagonal = std::hypot(0.5 * ax, ay);
  const auto bond = [](double r) { return r < 1.0 ? r * (1.0 - r) : 0.0; };
  const double analytic = n * m * (bond(ax) + 2.0 * bond(diagonal)) / (2.0 * L * L);
  EXPECT_NEAR(r.rest.pressure, analytic, 1e-6 * analytic);
  EXPECT_NEAR(stress(sim.measure(), L).pressure(), analytic, 1e-6 * analytic)
      << "the engine's virial says the same";
  EXPECT_EQ(sim.state().contacts.size(), static_cast<std::size_t>(3 * n * m));
}

// Two disks pressed together (xi = 0.1, Coulomb limit mu kn xi = 0.05) with a spring delta0,
// that have just drifted by `slide` tangentially: the spring FIRE leaves them (evaluate_static:
// the stick test with delta0 + slide), or that one step of the dynamics leaves (without dashpots,
// so that both see the same trial force; the test there is with delta0).
double spring_after_the_drift(double delta0, double slide, TangentialRule rule, bool fire) {
  SystemState s;
  s.box.L = 10.0;
  s.particles.add(0.0, 0.0, 1.0);
  s.particles.add(0.9, 0.0, 1.0);
  s.contacts.push_back({0, 1, delta0});
  ContactLaw law = testing::friction(0.5, rule);
  law.eta_t = 0.0;
  law.eta_n = 0.0;
  Simulation sim(s, law, ShearProtocol{}, one_thread());
  // v_t = -(r_i w_i + r_j w_j): disk 0 spinning at w gives v_t = -0.5 w; slide = v_t dt.
  sim.mutable_particles().spin[0] = -2.0 * slide / 0.05;
  if (fire) {
    FireState state;
    state.path_dt = 0.05;  // the last drift, not yet in the spring
    sim.fire(state, FireParameters{}, 0);
  } else {
    sim.step();
  }
  return sim.state().contacts.at(0).delta;
}

TEST(Fire, ASpringBelowTheCoulombLimitFollowsThePathAndOnePastItSlides) {
  const auto frozen = TangentialRule::kFrozen, rescale = TangentialRule::kRescale;
  for (TangentialRule rule : {frozen, rescale}) {
    for (bool fire : {true, false}) {
      // Well below the limit both keep the spring and add the slide: 0.02 + 0.01.
      EXPECT_NEAR(spring_after_the_drift(0.02, 0.01, rule, fire), 0.03, 1e-15);
      // Past it and sliding on (kt delta = 0.06 > 0.05): frozen keeps delta, rescale puts it on
      // the limit.
      EXPECT_NEAR(spring_after_the_drift(0.06, 0.01, rule, fire), rule == frozen ? 0.06 : 0.05,
                  1e-15);
    }
  }
  // Where they differ. A slide that carries the spring past the limit: the dynamics' test with
  // the old 0.045 sticks and leaves 0.055, over the limit; FIRE's slides (frozen: 0.045 kept).
  EXPECT_NEAR(spring_after_the_drift(0.045, 0.01, frozen, false), 0.055, 1e-15);
  EXPECT_NEAR(spring_after_the_drift(0.045, 0.01, frozen, true), 0.045, 1e-15);
  EXPECT_NEAR(spring_after_the_drift(0.045, 0.01, rescale, true), 0.05, 1e-15);
  // A step back from past the limit: FIRE's spring sticks again (0.06 - 0.02); without a dashpot
  // the dynamics' old-delta test keeps it sliding, frozen at 0.06.
  EXPECT_NEAR(spring_after_the_drift(0.06, -0.02, frozen, true), 0.04, 1e-15);
  EXPECT_NEAR(spring_after_the_drift(0.06, -0.02, frozen, false), 0.06, 1e-15);
}

TEST(Fire, AFrictionalPackingEndsBalancedHoldingItsSprings) {
  // Compressed by 2e-3 from a packing at rest: the new tangential displacements load the
  // springs, and the balanced state FIRE reaches holds them (torques balance with springs
  // loaded), some at the Coulomb limit, none past it with a force above it.
  Simulation sim(testing::packed(200, 0.86, 3, 20000), testing::friction(0.1), ShearProtocol{},
                 one_thread());
  ASSERT_EQ(relax(sim, fire_rule(1e-4)).rest_class, RestClass::kBalanced);
  compress_to(sim, packing_fraction(sim) + 2e-3);
  const RelaxResult r = relax(sim, fire_rule(1e-4));
  ASSERT_EQ(r.rest_class, RestClass::kBalanced);
  const SystemState s = sim.state();
  std::size_t loaded = 0;
  for (const Contact& c : s.contacts) loaded += std::fabs(c.delta) > 1e-6 * overlap(s, c.i, c.j);
  EXPECT_GT(loaded, s.contacts.size() / 2) << "the springs carry load at rest";
  // The same test through the damped dynamics' own measure: the state stays balanced.
  EXPECT_LE(measure_rest(s, sim.law()).force_ratio, 1e-4);
}

TEST(Fire, ACreepingPackingIsNotAcceptedAsAtRest) {
  Simulation sim(testing::packed(200, 0.86, 3, 20000), testing::friction(0.1), ShearProtocol{},
                 one_thread());
  relax(sim, fire_rule(1e-4));
  compress_to(sim, packing_fraction(sim) + 2e-3);
  FireState state = fire_start(FireParameters{}, 0.05);
  sim.fire(state, FireParameters{}, 20);  // on its way, not there
  RestMeasure on_the_way = measure_rest(sim.state(), sim.law());
  on_the_way.temperature = 0.0;
  EXPECT_GT(on_the_way.force_ratio, 1e-3);
  EXPECT_EQ(classify(on_the_way, {1e-8, 1e-3, 1e-8}), RestClass::kMoving);
  const RelaxResult r = relax(sim, fire_rule(1e-3));
  EXPECT_EQ(r.rest_class, RestClass::kBalanced);
  EXPECT_GT(r.steps, 20u) << "more than one test";
}

TEST(Fire, NotConvergingIsAnErrorNamingPhiTheForceRatioAndP) {
  Simulation sim(testing::packed(200, 0.86, 3, 2000), testing::friction(0.1), ShearProtocol{},
                 one_thread());
  RelaxSettings settings = fire_rule(1e-15);
  settings.max_steps = 200;
  try {
    relax(sim, settings);
    FAIL() << "expected RelaxationError";
  } catch (const RelaxationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fire"), std::string::npos) << what;
    EXPECT_NE(what.find("phi = 0.86"), std::string::npos) << what;
    EXPECT_NE(what.find("static force ratio"), std::string::npos) << what;
    EXPECT_NE(what.find("P = "), std::string::npos) << what;
    EXPECT_NE(what.find("200 FIRE iterations"), std::string::npos) << what;
  }
}

TEST(Fire, NeedsTheRuleOfRest) {
  Simulation sim(testing::packed(50, 0.86, 3, 200), ContactLaw{}, ShearProtocol{}, one_thread());
  RelaxSettings settings = fire_rule(1e-3);
  settings.mechanical_rest = false;
  EXPECT_THROW(relax(sim, settings), std::invalid_argument);
}

TEST(Fire, BitwiseTheSameForAnyThreadCount) {
  const SystemState start = testing::packed(600, 0.845, 5, 3000);
  auto run = [&](int threads) {
    Simulation sim(start, testing::friction(0.5), ShearProtocol{}, {0.05, 0.3, threads, false});
    relax(sim, fire_rule(1e-6));
    compress_to(sim, 0.85);
    relax(sim, fire_rule(1e-6));
    return sim.state();
  };
  const SystemState a = run(1), b = run(2);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles.x[i], b.particles.x[i]) << i;
    ASSERT_EQ(a.particles.y[i], b.particles.y[i]) << i;
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t k = 0; k < a.contacts.size(); ++k) ASSERT_EQ(a.contacts[k].delta, b.contacts[k].delta);
  EXPECT_EQ(a.step, b.step);
}

TEST(Fire, ItsIterationsAreTheClocksSteps) {
  // relax_time under FIRE is work in steps of the dynamics: one dt per iteration.
  Simulation sim(testing::packed(100, 0.86, 2, 500), ContactLaw{}, ShearProtocol{}, one_thread());
  const double t0 = sim.time();
  const RelaxResult r = relax(sim, fire_rule(1e-4));
  EXPECT_DOUBLE_EQ(sim.time() - t0, static_cast<double>(r.steps) * 0.05);
  EXPECT_EQ(r.steps % 20, 0u) << "tested every t_check = 1 tau = 20 iterations";
}

}  // namespace
}  // namespace fj::dem
