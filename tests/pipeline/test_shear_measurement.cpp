// "Shear a state and take the reported cycle's G" (pipeline/runs/ShearMeasurement.h), the one rule the
// shear stage and find_phic's dynamic method share: its G is the in-phase projection of the
// stress over the last cycle, computed here independently from the record.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/Packings.h"
#include "pipeline/runs/ShearMeasurement.h"

namespace fj::pipeline {
namespace {

TEST(ShearMeasurement, ReportsTheInPhaseModulusOfTheLastCycle) {
  protocol::ShearSpec spec;
  spec.law = dem::testing::friction(0.1);
  spec.gamma0 = 1e-4;
  spec.omega = 2.0 * std::numbers::pi / (12000 * 0.05);  // 12000 steps a cycle: samples align
  spec.cycles = 2;
  spec.sample_every = 10;
  spec.integrator = {0.05, 0.3, 1};
  const ShearMeasurement m = shear_and_measure(dem::testing::packed(200, 0.88, 2, 20000), spec);
  ASSERT_EQ(m.cycles.size(), 2u);
  EXPECT_EQ(m.reported().cycle, 1u) << "the last cycle, not the start-up";
  EXPECT_EQ(m.loop.cycle, 1u);

  // gamma = gamma0 (1 - cos wt): sigma ~ s0 - G gamma0 cos wt + G'' gamma0 sin wt, so
  // G = -(2 / (gamma0 T)) int_cycle sigma cos wt dt, by the trapezoid rule over its samples.
  const double period = 2.0 * std::numbers::pi / spec.omega;
  const double t_begin = m.reported().t_begin, t_end = m.reported().t_end;
  EXPECT_NEAR(t_end - t_begin, period, 0.1);
  double integral = 0.0;
  const auto& t = m.record.time;
  const auto& s = m.record.shear_stress;
  std::size_t intervals = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k - 1] < t_begin - 1e-9 || t[k] > t_end + 1e-9) continue;
    integral += 0.5 * (t[k] - t[k - 1]) *
                (s[k - 1] * std::cos(spec.omega * t[k - 1]) + s[k] * std::cos(spec.omega * t[k]));
    ++intervals;
  }
  EXPECT_EQ(intervals, 1200u) << "the cycle is whole sample intervals";
  const double g = -2.0 / (spec.gamma0 * (t_end - t_begin)) * integral;
  EXPECT_GT(g, 0.05) << "a jammed packing resists";
  EXPECT_NEAR(m.reported().storage / g, 1.0, 2e-3);
}

}  // namespace
}  // namespace fj::pipeline
