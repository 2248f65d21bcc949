// The protocols of SPEC §4 on small systems: generate, compress, shear.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "dem/Observables.h"
#include "dem/RandomPlacement.h"
#include "protocol/Compress.h"
#include "protocol/Generate.h"
#include "protocol/RestCheck.h"
#include "protocol/ShearRun.h"

namespace fj::protocol {
namespace {

GenerateSpec small_generate(std::uint64_t seed) {
  GenerateSpec g;
  g.n = 64;
  g.phi_initial = 0.75;
  g.seed = seed;
  g.relax.criteria.temperature_threshold = 1e-8;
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
  compress(start, spec, [&](double phi, const dem::SystemState& s, const SavedRest&) {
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
  EXPECT_THROW(compress(start, spec, [&](double, const dem::SystemState&, const SavedRest&) { ++calls; }),
               std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

CompressSpec rest_spec(double mu) {
  CompressSpec spec;
  spec.law.mu = mu;
  spec.delta_phi = 1e-3;
  spec.relax.min_time = 1.0;
  spec.relax.mechanical_rest = true;
  spec.relax.criteria.force_tolerance = 1e-2;
  spec.relax.max_steps = 2'000'000;
  spec.verify_time = 20.0;
  spec.verify_rtol = 1e-3;
  spec.integrator.threads = 1;
  for (int k = 0; k <= 14; ++k) spec.save.push_back(0.80 + 0.005 * k);  // 0.80 .. 0.87
  return spec;
}

struct Saved {
  double phi;
  dem::SystemState state;
  SavedRest rest;
};

std::vector<Saved> run(const dem::SystemState& start, const CompressSpec& spec,
                       std::vector<double>* trajectory = nullptr) {
  std::vector<Saved> out;
  compress(
      start, spec,
      [&](double phi, const dem::SystemState& s, const SavedRest& r) { out.push_back({phi, s, r}); },
      CompressHooks{[&](double phi) {
                      if (trajectory) trajectory->push_back(phi);
                    },
                    {}, {}});
  return out;
}

TEST(Compress, RuleOfRestSavesStatesThatAreBalancedOrUnjammedAndVerified) {
  const dem::SystemState start = generate(small_generate(5));
  const CompressSpec spec = rest_spec(0.1);
  const std::vector<Saved> saved = run(start, spec);
  ASSERT_EQ(saved.size(), spec.save.size());
  std::size_t balanced = 0, unjammed = 0;
  for (const Saved& s : saved) {
    // The record is the saved state's own: measured again, it says the same.
    const dem::RestMeasure again = dem::measure_rest(s.state, spec.law);
    EXPECT_EQ(again.force_ratio, s.rest.rest.force_ratio);
    EXPECT_EQ(dem::classify(again, spec.relax.criteria), s.rest.rest_class);
    EXPECT_NE(s.rest.rest_class, dem::RestClass::kMoving) << "phi = " << s.phi;
    if (s.rest.rest_class == dem::RestClass::kBalanced) {
      ++balanced;
      EXPECT_LE(s.rest.rest.force_ratio, 1e-2);
      EXPECT_GE(s.rest.windows, 1);
      EXPECT_LE(s.rest.pressure_change, 1e-3) << "phi = " << s.phi;
      EXPECT_GE(s.rest.relax_time, spec.verify_time);
    } else {
      ++unjammed;
      EXPECT_LT(s.rest.rest.pressure, spec.relax.criteria.pressure_floor);
    }
  }
  EXPECT_GT(balanced, 0u) << "0.87 is above phi_c of 64 disks";
  EXPECT_GT(unjammed, 0u) << "0.80 is below it";
}

TEST(Compress, CoarseScheduleIsOneTrajectoryThroughEverySavePhi) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec fine = rest_spec(0.1);
  fine.save = {0.80, 0.87};
  for (int k = 1; k <= 69; ++k) fine.save.push_back(0.80 + 1e-3 * k);  // every step from 0.80
  std::sort(fine.save.begin(), fine.save.end());
  CompressSpec coarse = fine;
  coarse.save = {0.76, 0.80, 0.87};
  coarse.coarse_delta_phi = 5e-3;
  coarse.fine_above = 0.01;
  std::vector<double> path;
  const std::vector<Saved> saved = run(start, coarse, &path);
  ASSERT_EQ(saved.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(saved[k].phi, coarse.save[k], 1e-12);
    EXPECT_NEAR(saved[k].state.packing_fraction(), coarse.save[k], 1e-12);
    EXPECT_NE(saved[k].rest.rest_class, dem::RestClass::kMoving);
  }
  // One trajectory: phi only grows along the reported path, and the clock of the saved states
  // too (the coarse excursion past the first balanced state is not part of it).
  EXPECT_TRUE(std::is_sorted(path.begin(), path.end()));
  EXPECT_EQ(std::adjacent_find(path.begin(), path.end()), path.end());
  EXPECT_LT(saved[0].state.time(), saved[1].state.time());
  EXPECT_LT(saved[1].state.time(), saved[2].state.time());
  // Fine (1e-3) steps from the last unjammed coarse state through the first balanced one.
  std::vector<double> fine_path;
  const std::vector<Saved> all = run(start, fine, &fine_path);
  double phi_j = 0.0;
  for (const Saved& s : all)
    if (s.rest.rest_class == dem::RestClass::kBalanced) { phi_j = s.phi; break; }
  ASSERT_GT(phi_j, 0.0);
  std::size_t fine_steps = 0;
  for (std::size_t k = 1; k < path.size(); ++k) fine_steps += path[k] - path[k - 1] < 1.5e-3;
  EXPECT_GE(fine_steps, 5u) << "fine steps around phi_c";
  EXPECT_LT(path.size(), fine_path.size()) << "coarse steps below and above";
}

TEST(Compress, CoarseScheduleNeedsTheRuleOfRest) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec = rest_spec(0.1);
  spec.relax.mechanical_rest = false;
  spec.coarse_delta_phi = 5e-3;
  EXPECT_THROW(run(start, spec), std::invalid_argument);
}

TEST(Compress, CoarseStepMustLandOnTheFineGrid) {
  CompressSpec spec = rest_spec(0.1);
  spec.coarse_delta_phi = 2e-3;
  EXPECT_NO_THROW(check_schedule(spec));
  for (double bad : {2.5e-3, 5e-4}) {
    spec.coarse_delta_phi = bad;
    EXPECT_THROW(check_schedule(spec), std::invalid_argument) << bad;
    int calls = 0;
    const dem::SystemState start = generate(small_generate(5));
    EXPECT_THROW(compress(start, spec, [&](double, const dem::SystemState&, const SavedRest&) {
                   ++calls;
                 }), std::invalid_argument);
    EXPECT_EQ(calls, 0) << "refused before any state is handed over";
  }
}

void expect_bitwise_equal(const dem::SystemState& a, const dem::SystemState& b, double phi) {
  EXPECT_EQ(a.particles.x, b.particles.x) << "phi " << phi;
  EXPECT_EQ(a.particles.y, b.particles.y) << "phi " << phi;
  EXPECT_EQ(a.particles.px, b.particles.px) << "phi " << phi;
  EXPECT_EQ(a.particles.py, b.particles.py) << "phi " << phi;
  EXPECT_EQ(a.particles.spin, b.particles.spin) << "phi " << phi;
  EXPECT_EQ(a.step, b.step) << "phi " << phi;
  ASSERT_EQ(a.contacts.size(), b.contacts.size()) << "phi " << phi;
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    EXPECT_EQ(a.contacts[c].i, b.contacts[c].i);
    EXPECT_EQ(a.contacts[c].j, b.contacts[c].j);
    EXPECT_EQ(a.contacts[c].delta, b.contacts[c].delta);
  }
}

// A whole compression with a cursor taken after every step (as a checkpoint would take it).
struct WholeRun {
  std::vector<Saved> saved;
  std::vector<CompressCursor> cursors;
};

WholeRun with_a_cursor_after_every_step(const dem::SystemState& start, const CompressSpec& spec) {
  WholeRun w;
  CompressHooks hooks;
  hooks.checkpoint_due = [] { return true; };
  hooks.checkpoint = [&](const CompressCursor& c) { w.cursors.push_back(c); };
  compress(
      start, spec,
      [&](double phi, const dem::SystemState& s, const SavedRest& r) { w.saved.push_back({phi, s, r}); },
      hooks);
  return w;
}

// What a compression resumed from `cursor` hands over.
std::vector<Saved> resumed(const dem::SystemState& start, const CompressSpec& spec,
                           const CompressCursor& cursor) {
  std::vector<Saved> out;
  compress(
      start, spec,
      [&](double phi, const dem::SystemState& s, const SavedRest& r) { out.push_back({phi, s, r}); },
      {}, &cursor);
  return out;
}

TEST(Compress, ResumedFromAnyCursorItSavesBitwiseWhatTheWholeRunSaved) {
  // The coarse schedule (search, back, fine, above), so that every field of the cursor matters;
  // a cursor after every step. Going on from one must hand over, bitwise, the states the
  // uninterrupted run handed over after it, and none before it.
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec = rest_spec(0.1);
  spec.save = {0.76, 0.80, 0.82, 0.84, 0.86, 0.87};
  spec.coarse_delta_phi = 5e-3;
  spec.fine_above = 0.01;
  const auto [whole, cursors] = with_a_cursor_after_every_step(start, spec);
  ASSERT_EQ(whole.size(), spec.save.size());
  std::size_t searching = 0, fine = 0, above = 0;
  for (const CompressCursor& c : cursors) {
    searching += c.phase == CompressPhase::kSearch && c.last_unjammed.has_value();
    fine += c.phase == CompressPhase::kFine;
    above += c.phase == CompressPhase::kAbove;
  }
  ASSERT_GT(searching, 0u);
  ASSERT_GT(fine, 0u);
  ASSERT_GT(above, 0u) << "the run passes every phase";

  const std::size_t picks[] = {0, searching - 1, searching + fine / 2, cursors.size() - 1};
  for (const std::size_t pick : picks) {
    const CompressCursor& from = cursors[pick];
    const std::vector<Saved> rest = resumed(start, spec, from);
    const double phi_from = from.state.packing_fraction();
    std::size_t before = 0;
    while (before < whole.size() && whole[before].phi <= phi_from + 1e-12) ++before;
    ASSERT_EQ(rest.size(), whole.size() - before) << "cursor " << pick << " at phi " << phi_from;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      EXPECT_EQ(rest[k].phi, whole[before + k].phi);
      expect_bitwise_equal(rest[k].state, whole[before + k].state, rest[k].phi);
      EXPECT_EQ(rest[k].rest.relax_time, whole[before + k].rest.relax_time);
      EXPECT_EQ(rest[k].rest.windows, whole[before + k].rest.windows);
    }
  }
}

// The N = 4000 gallery's resumed compression left the uninterrupted one after a pause in the
// creeping contact network below phi_c (docs/rest.md): the cursor's state had dropped the
// springs of pairs just come apart, which the next affine step pressed back into contact. Here
// a frictional compression step by step through that network (short relaxations, so that
// contacts open and close at every step), a cursor after every step: the cursors that hold
// such a spring exist, and going on from each hands over, bitwise, what the whole run did.
TEST(Compress, ResumedInAContactNetworkBelowPhiCItSavesBitwiseWhatTheWholeRunSaved) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec;
  spec.law.mu = 1.0;
  spec.delta_phi = 1e-3;
  spec.relax.min_time = 2.0;
  spec.relax.criteria.temperature_threshold = 1e-5;
  spec.relax.max_steps = 2'000'000;
  spec.integrator.threads = 1;
  for (int k = 0; k <= 100; ++k) spec.save.push_back(0.75 + 1e-3 * k);  // every step, 0.75-0.85
  const auto [whole, cursors] = with_a_cursor_after_every_step(start, spec);
  ASSERT_EQ(whole.size(), spec.save.size());
  ASSERT_EQ(cursors.size() + 2, whole.size());  // cursors[c] is at step c + 1, whole[k] at k
  std::vector<std::size_t> apart;  // cursors holding more springs than the state saved there
  for (std::size_t k = 0; k < cursors.size(); ++k)
    if (cursors[k].state.contacts.size() > whole[k + 1].state.contacts.size()) apart.push_back(k);
  ASSERT_FALSE(apart.empty()) << "no pair just apart at any cursor: the test shows nothing";
  for (std::size_t n = 0; n < std::min<std::size_t>(apart.size(), 3); ++n) {
    const std::size_t pick = apart[n * (apart.size() - 1) / 2];
    const std::vector<Saved> rest = resumed(start, spec, cursors[pick]);
    ASSERT_EQ(rest.size(), whole.size() - pick - 2) << "cursor " << pick;
    for (std::size_t k = 0; k < rest.size(); ++k)
      expect_bitwise_equal(rest[k].state, whole[pick + 2 + k].state, rest[k].phi);
  }
  // The old cursor: the state saved there (its overlapping pairs only). Going on from it leaves
  // the whole run's trajectory from some cursor on, which is what the fix is for.
  std::size_t left = 0;
  for (const std::size_t pick : apart) {
    CompressCursor old = cursors[pick];
    old.state.contacts = whole[pick + 1].state.contacts;
    left += resumed(start, spec, old).back().state.particles.x != whole.back().state.particles.x;
  }
  EXPECT_GT(left, 0u) << "no cursor's lost spring mattered: the test shows nothing";
}

TEST(Compress, ACursorOffThisCompressionsGridIsRefused) {
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec = rest_spec(0.1);
  spec.save = {0.80};
  CompressCursor c;
  c.state = start;
  c.k = 3;  // the state is at step 0
  const auto nothing = [](double, const dem::SystemState&, const SavedRest&) {};
  EXPECT_THROW(compress(start, spec, nothing, {}, &c), std::invalid_argument);
  c.k = 999;  // beyond the last save
  EXPECT_THROW(compress(start, spec, nothing, {}, &c), std::invalid_argument);
}

TEST(Compress, AVerificationThatNeverSettlesIsAnErrorNamingItsWindows) {
  // verify_rtol = 0 asks for a pressure that does not change at all: no state gives it, so the
  // cap on windows ends the compression with an error instead of relaxing forever.
  const dem::SystemState start = generate(small_generate(5));
  CompressSpec spec = rest_spec(0.1);
  spec.save = {0.87};
  spec.verify_rtol = 0.0;
  spec.verify_max_windows = 2;
  try {
    run(start, spec);
    FAIL() << "a verification that never settles was accepted";
  } catch (const dem::RelaxationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("0.87"), std::string::npos) << what;
    EXPECT_NE(what.find("2 windows of 20 tau"), std::string::npos) << what;
  }
}

TEST(RestCheck, AStateAtRestKeepsItsClassAndGAndACreepingOneDoesNot) {
  // A frictional packing well above phi_c, relaxed to a tight rest; then the same packing right
  // after an affine step of 1e-2 (its contacts not yet rearranged). (The same test at mu = 0.5
  // moves G_static by 3.4% while the force ratio stays ~1e-7 and P moves by 2e-5: G_static of
  // a state at rest is not always as still as its forces; docs/rest.md.)
  dem::ContactLaw law;
  law.mu = 1.0;
  const dem::IntegratorSettings integrator{0.05, 0.3, 1};
  dem::Simulation sim(dem::random_placement(100, 0.87, 4), law, dem::ShearProtocol{}, integrator);
  dem::RelaxSettings tight;
  tight.mechanical_rest = true;
  tight.criteria.force_tolerance = 1e-6;
  tight.max_steps = 2'000'000;
  dem::relax(sim, tight);
  const RestCheck rest = check_rest(sim.state(), law, integrator, 200.0);
  EXPECT_EQ(rest.before.status, linear::ResponseStatus::kRigid);
  EXPECT_TRUE(rest.kept(0.01)) << "G " << rest.before.g << " -> " << rest.after.g;
  EXPECT_LT(std::fabs(rest.g_change()), 1e-3);
  EXPECT_LT(std::fabs(rest.g_stuck_change()), 1e-3);
  EXPECT_EQ(rest.contacts_made + rest.contacts_broken, 0u) << "no network contact came or went";

  dem::compress_to(sim, dem::packing_fraction(sim) + 1e-2);
  sim.run(1);
  const RestCheck creeping = check_rest(sim.state(), law, integrator, 200.0);
  EXPECT_GT(creeping.before.rest.force_ratio, 1e-2);
  EXPECT_LT(creeping.after.rest.force_ratio, creeping.before.rest.force_ratio);
  EXPECT_FALSE(creeping.kept(0.01)) << "G " << creeping.before.g << " -> " << creeping.after.g;
  EXPECT_GT(std::fabs(creeping.g_stuck_change()), 1e-2);
  EXPECT_GT(creeping.max_displacement, 10.0 * rest.max_displacement)
      << "at rest " << rest.max_displacement << ", creeping " << creeping.max_displacement;
  EXPECT_GT(creeping.contacts_made + creeping.contacts_broken, 0u);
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
