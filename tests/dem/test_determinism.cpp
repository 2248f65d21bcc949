// Test 8: determinism. Two runs, and a 1-thread and a 2-thread run, give bitwise equal states
// and stress samples.

#include <gtest/gtest.h>

#include <cstring>

#include "Packings.h"
#include "dem/Observables.h"

namespace fj::dem {
namespace {

struct Run {
  SystemState state;
  std::vector<double> stress;
};

Run sheared_run(int threads) {
  const SystemState s = testing::packed(2000, 0.86, 21, 1000);
  Simulation sim(s, testing::friction(0.1), ShearProtocol{0.01, 0.01}, {0.05, 0.3, threads});
  Run r;
  for (int n = 0; n < 2000; ++n) {
    sim.step(n % 10 == 0);
    if (sim.sample().measured) r.stress.push_back(stress(sim.sample(), sim.box().L).xy);
  }
  r.state = sim.state();
  return r;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_identical(const Run& a, const Run& b) {
  const Particles &p = a.state.particles, &q = b.state.particles;
  EXPECT_TRUE(bitwise_equal(p.x, q.x));
  EXPECT_TRUE(bitwise_equal(p.y, q.y));
  EXPECT_TRUE(bitwise_equal(p.px, q.px));
  EXPECT_TRUE(bitwise_equal(p.py, q.py));
  EXPECT_TRUE(bitwise_equal(p.spin, q.spin));
  EXPECT_TRUE(bitwise_equal(a.stress, b.stress));
  ASSERT_EQ(a.state.contacts.size(), b.state.contacts.size());
  EXPECT_EQ(std::memcmp(a.state.contacts.data(), b.state.contacts.data(),
                        a.state.contacts.size() * sizeof(Contact)),
            0);
}

TEST(Determinism, TwoRunsAreBitwiseEqual) { expect_identical(sheared_run(1), sheared_run(1)); }

TEST(Determinism, OneAndTwoThreadsAreBitwiseEqual) {
  expect_identical(sheared_run(1), sheared_run(2));
}

TEST(Determinism, ThreeThreadsAreBitwiseEqualToOne) {
  // Three shares of the blocks instead of two (on two CPUs, so threads also get descheduled).
  expect_identical(sheared_run(1), sheared_run(3));
}

}  // namespace
}  // namespace fj::dem
