// Test 7: the cell/Verlet list finds exactly the pairs of a brute-force O(N^2) search, on
// random sheared configurations and across the Lees-Edwards faces; and its contract: no
// contact is ever missed between rebuilds, the tangential history survives rebuilds, is
// dropped when a contact opens, and is saved and restored exactly.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "Packings.h"
#include "dem/NeighbourList.h"
#include "dem/PairForces.h"
#include "dem/Observables.h"
#include "dem/Random.h"
#include "dem/Relaxation.h"

namespace fj::dem {
namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

PairSet listed(const NeighbourList& list) {
  PairSet s;
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    const std::uint32_t a = list.owner_of[k], b = list.partner[k];
    EXPECT_TRUE(s.emplace(std::min(a, b), std::max(a, b)).second) << "pair listed twice";
  }
  return s;
}

TEST(NeighbourList, MatchesBruteForceOnRandomShearedBoxes) {
  Random rng(3);
  for (std::size_t n : {6u, 40u, 400u}) {  // 6 disks: a box too small for cells
    for (double gamma : {0.0, 0.13, 0.5, 0.77, -0.31, 3.4}) {
      SystemState s = random_placement(n, 0.8, 100 + n);
      s.box.strain = gamma;
      for (double skin : {0.1, 0.3}) {
        NeighbourList list(skin);
        list.build(s.particles, s.box);
        const auto brute = brute_force_pairs(s.particles, s.box, skin);
        const PairSet expected(brute.begin(), brute.end());
        EXPECT_EQ(listed(list), expected) << "n " << n << " gamma " << gamma << " skin " << skin;
        // Some of them straddle the y faces.
        std::size_t across = 0;
        for (const auto& [i, j] : expected)
          across += std::fabs(s.particles.y[i] - s.particles.y[j]) > 0.5 * s.box.L;
        if (n == 400) {
          EXPECT_GT(across, 0u);
        }
      }
    }
    (void)rng;
  }
}

// The particle pass sums each disk's pair forces in a fixed order (PairForces.h): its own pairs
// in row order, then the pairs it is the partner of, ascending. Every pair must be in its
// partner's list exactly once, in that order; and a hand-made set of pair forces sums to the
// net force a direct loop over the pairs gives (+F on the owner, -F on the partner, F_t on both).
TEST(NeighbourList, EachPairIsInItsPartnersListOnceAndTheSumsAreTheDirectOnes) {
  const SystemState s = random_placement(400, 0.85, 7);
  NeighbourList list(0.3);
  list.build(s.particles, s.box);
  const std::size_t n = s.particles.size(), m = list.pair_count();
  ASSERT_EQ(list.partnered_start.size(), n + 1);
  ASSERT_EQ(list.partnered.size(), m);
  std::vector<int> seen(m, 0);
  for (std::size_t j = 0; j < n; ++j)
    for (std::uint32_t q = list.partnered_start[j]; q < list.partnered_start[j + 1]; ++q) {
      const std::uint32_t k = list.partnered[q];
      EXPECT_EQ(list.partner[k], j);
      ++seen[k];
      if (q > list.partnered_start[j]) EXPECT_LT(list.partnered[q - 1], k);
    }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));

  std::vector<double> pfx(m), pfy(m), pft(m);
  for (std::size_t k = 0; k < m; ++k) {  // forces with a sign and a scale of their own
    pfx[k] = std::ldexp(1.0 + 0.37 * static_cast<double>(k % 11), -static_cast<int>(k % 5));
    pfy[k] = -0.5 * pfx[k] + 0.125 * static_cast<double>(k % 3);
    pft[k] = 0.01 * static_cast<double>(k % 7) - 0.03;
  }
  std::vector<double> fx(n), fy(n), ft(n);
  sum_pair_forces(list.row_start.data(), list.partnered_start.data(), list.partnered.data(),
                  pfx.data(), pfy.data(), pft.data(), 0, n, fx.data(), fy.data(), ft.data());
  std::vector<double> ex(n, 0.0), ey(n, 0.0), et(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // the same order: owned pairs, then partnered ones
    for (std::size_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      ex[i] += pfx[k];
      ey[i] += pfy[k];
      et[i] += pft[k];
    }
    for (std::size_t k = 0; k < m; ++k)
      if (list.partner[k] == i) {
        ex[i] -= pfx[k];
        ey[i] -= pfy[k];
        et[i] += pft[k];
      }
  }
  EXPECT_EQ(fx, ex);
  EXPECT_EQ(fy, ey);
  EXPECT_EQ(ft, et);
  double total_x = 0.0;  // Newton's third law: the net forces cancel
  for (double f : fx) total_x += f;
  EXPECT_NEAR(total_x, 0.0, 1e-9);
}

TEST(NeighbourList, NeverMissesAContactUnderShear) {
  SystemState s = testing::packed(300, 0.85, 8, 500);
  Simulation sim(s, testing::friction(0.3), ShearProtocol{0.2, 0.01}, {0.05, 0.2, 1});
  const auto builds = sim.neighbours().builds();
  for (int block = 0; block < 40; ++block) {
    sim.run(50);
    const SystemState now = sim.state();
    const auto touching = brute_force_pairs(now.particles, now.box, 1e-300);
    const PairSet all = listed(sim.neighbours());
    for (const auto& pr : touching) ASSERT_TRUE(all.count(pr)) << "contact missed by the list";
  }
  EXPECT_GT(sim.neighbours().builds(), builds + 3) << "rebuilds were exercised";
}

TEST(NeighbourList, HistorySurvivesRebuildsAndIsDroppedWhenAContactOpens) {
  SystemState s = testing::packed(300, 0.85, 9, 500);
  Simulation sim(s, testing::friction(0.3), ShearProtocol{0.1, 0.02}, {0.05, 0.2, 1});
  std::size_t rebuilds_checked = 0;
  for (int n = 0; n < 3000; ++n) {
    const NeighbourList before = sim.neighbours();
    const SystemState state_before = sim.state();
    sim.step();
    const NeighbourList& after = sim.neighbours();
    if (after.builds() != before.builds()) {
      // The step began with a rebuild: every contact it started with must still carry its
      // history in the new list (then advanced by one step, so compare the pre-step state).
      ++rebuilds_checked;
      for (const Contact& c : state_before.contacts) {
        ASSERT_GE(after.find(c.i, c.j), 0);
      }
    }
    // Pairs apart after this step's force evaluation have no history.
    for (std::size_t k = 0; k < after.pair_count(); ++k) {
      const std::uint32_t i = after.owner_of[k], j = after.partner[k];
      const bool was_touching = std::any_of(state_before.contacts.begin(), state_before.contacts.end(),
                                            [&](const Contact& c) {
                                              return c.i == std::min(i, j) && c.j == std::max(i, j);
                                            });
      if (!was_touching) {
        ASSERT_EQ(after.delta[k], 0.0);
      }
    }
    if (rebuilds_checked >= 3) break;
  }
  EXPECT_GE(rebuilds_checked, 3u);
}

TEST(NeighbourList, RebuildCarriesHistoryBitwise) {
  SystemState s = testing::packed(300, 0.85, 10, 500);
  Simulation sim(s, testing::friction(0.3), ShearProtocol{0.05, 0.02}, {0.05, 0.3, 1});
  sim.run(400);
  const SystemState a = sim.state();
  std::size_t with_history = 0;
  for (const Contact& c : a.contacts) with_history += c.delta != 0.0;
  ASSERT_GT(with_history, 100u);
  NeighbourList rebuilt = sim.neighbours();
  rebuilt.build(a.particles, a.box);
  for (const Contact& c : a.contacts) {
    const std::ptrdiff_t k = rebuilt.find(c.i, c.j);
    ASSERT_GE(k, 0);
    EXPECT_EQ(rebuilt.delta[static_cast<std::size_t>(k)], c.delta);
  }
}

TEST(NeighbourList, SavedStateRestoresHistoryAndContinuesIdentically) {
  SystemState s = testing::packed(300, 0.85, 12, 500);
  const ShearProtocol shear{0.05, 0.02};
  Simulation original(s, testing::friction(0.3), shear, {0.05, 0.3, 1});
  original.run(777);
  const SystemState saved = original.state();
  Simulation restored(saved, testing::friction(0.3), shear, {0.05, 0.3, 1});
  const SystemState again = restored.state();
  ASSERT_EQ(again.contacts.size(), saved.contacts.size());
  for (std::size_t c = 0; c < saved.contacts.size(); ++c) {
    EXPECT_EQ(again.contacts[c].i, saved.contacts[c].i);
    EXPECT_EQ(again.contacts[c].j, saved.contacts[c].j);
    EXPECT_EQ(again.contacts[c].delta, saved.contacts[c].delta);
  }
  // Forces do not depend on which non-touching pairs a list holds, so the restored run, whose
  // list was built at another time, follows the original exactly.
  original.run(1500);
  restored.run(1500);
  const Particles &p = original.particles(), &q = restored.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.x[i], q.x[i]);
    ASSERT_EQ(p.y[i], q.y[i]);
    ASSERT_EQ(p.px[i], q.px[i]);
    ASSERT_EQ(p.py[i], q.py[i]);
    ASSERT_EQ(p.spin[i], q.spin[i]);
  }
  EXPECT_EQ(original.time(), restored.time());
}

// A pair that touched at the last force evaluation and has come apart since still holds its
// spring until the next one. A compression step (rescale) can press it back into contact
// first: a Simulation made from state() (the overlapping pairs) then starts that contact with
// a spring of 0, one made from resume_state() with the spring it had. On a frictional packing
// compressed step by step, such states occur, and only resume_state() continues bitwise.
TEST(NeighbourList, ResumeStateKeepsTheSpringsOfPairsJustApart) {
  const ContactLaw law = testing::friction(1.0);
  const IntegratorSettings settings{0.05, 0.3, 1};
  Simulation original(testing::packed(300, 0.83, 14, 500), law, ShearProtocol{}, settings);
  std::size_t apart = 0, plain_diverged = 0;
  for (int round = 0; round < 30; ++round) {
    original.run(40);
    const SystemState plain = original.state(), resume = original.resume_state();
    ASSERT_GE(resume.contacts.size(), plain.contacts.size());
    const double phi_next = packing_fraction(original) + 1e-3;
    if (resume.contacts.size() == plain.contacts.size()) {
      compress_to(original, phi_next);
      continue;
    }
    ++apart;
    Simulation from_resume(resume, law, ShearProtocol{}, settings);
    Simulation from_plain(plain, law, ShearProtocol{}, settings);
    for (Simulation* sim : {&original, &from_resume, &from_plain}) {
      compress_to(*sim, phi_next);
      sim->run(40);
    }
    const Particles &p = original.particles(), &q = from_resume.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p.x[i], q.x[i]) << "round " << round;
      ASSERT_EQ(p.px[i], q.px[i]) << "round " << round;
      ASSERT_EQ(p.spin[i], q.spin[i]) << "round " << round;
    }
    plain_diverged += from_plain.particles().px != p.px;
  }
  EXPECT_GT(apart, 0u) << "no state held a spring of a pair just apart: the test shows nothing";
  EXPECT_GT(plain_diverged, 0u) << "state() lost no spring that the next step pressed back";
}

}  // namespace
}  // namespace fj::dem

namespace fj::dem {
namespace {

// Forces do not depend on which non-touching pairs are listed, so the skin (which only sets how
// many are listed and how often the list is rebuilt) never changes a result: that is why it is
// an execution setting, outside artifact keys.
TEST(NeighbourList, TheSkinNeverChangesTheTrajectory) {
  const SystemState s = testing::packed(300, 0.85, 13, 500);
  Simulation thin(s, testing::friction(0.3), ShearProtocol{0.05, 0.02}, {0.05, 0.12, 1});
  Simulation thick(s, testing::friction(0.3), ShearProtocol{0.05, 0.02}, {0.05, 0.45, 1});
  thin.run(3000);
  thick.run(3000);
  EXPECT_NE(thin.neighbours().builds(), thick.neighbours().builds());
  const Particles &a = thin.particles(), &b = thick.particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]);
    ASSERT_EQ(a.y[i], b.y[i]);
    ASSERT_EQ(a.px[i], b.px[i]);
    ASSERT_EQ(a.spin[i], b.spin[i]);
  }
}

}  // namespace
}  // namespace fj::dem
