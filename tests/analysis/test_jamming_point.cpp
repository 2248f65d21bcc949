// phi_c: the smallest saved phi with G(gamma0 = 1e-7) > G_th, by a coarse-then-fine scan.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "Noise.h"
#include "analysis/JammingPoint.h"

namespace fj::analysis {
namespace {

// phi = 0.80, 0.8001, ..., 0.8399: the compress stage's grid with Delta phi = 1e-4.
std::vector<double> grid(std::size_t n = 400) {
  std::vector<double> g;
  for (std::size_t i = 0; i < n; ++i) g.push_back(0.80 + 1e-4 * static_cast<double>(i));
  return g;
}

// A step at grid index `step` (G ~ 1e-6 below, G_lin ~ 0.1 from there), as in Fig S4.
struct Step {
  const std::vector<double>& phi;
  std::size_t step;
  std::size_t calls = 0;
  double operator()(double p) {
    ++calls;
    return p >= phi[step] - 1e-12 ? 0.1 + (p - phi[step]) : 1e-6;
  }
};

TEST(JammingPoint, FindsTheStepWithFewEvaluations) {
  const auto phi = grid();
  for (std::size_t step : {1u, 19u, 20u, 137u, 250u, 398u, 399u}) {
    Step g{phi, step};
    const JammingPointResult r = find_jamming_point(phi, std::ref(g));
    ASSERT_TRUE(r.found) << r.message;
    EXPECT_EQ(r.index, step);
    EXPECT_DOUBLE_EQ(r.phi_c, phi[step]);
    EXPECT_FALSE(r.at_grid_start);
    EXPECT_TRUE(r.step_confirmed) << r.message;
    EXPECT_EQ(g.calls, r.trials.size());
    // Stride 20: at most 21 coarse, 19 fine and 2 confirming evaluations, against 400.
    EXPECT_LE(g.calls, 42u) << "step " << step;
    // The record: every trial once, below G_th exactly at the phis below phi_c.
    std::vector<bool> seen(phi.size(), false);
    for (const JammingTrial& t : r.trials) {
      EXPECT_FALSE(seen[t.index]);
      seen[t.index] = true;
      EXPECT_DOUBLE_EQ(t.phi, phi[t.index]);
      EXPECT_EQ(t.g > 1e-3, t.index >= step);
    }
  }
}

TEST(JammingPoint, StepAtTheGridStartAndNoStep) {
  const auto phi = grid(50);
  Step at_start{phi, 0};
  const JammingPointResult r = find_jamming_point(phi, std::ref(at_start));
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.index, 0u);
  EXPECT_TRUE(r.at_grid_start);
  EXPECT_NE(r.message.find("may lie below"), std::string::npos) << r.message;

  auto never = [](double) { return 1e-5; };
  const JammingPointResult none = find_jamming_point(phi, never);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.message.find("not on the grid"), std::string::npos) << none.message;
  EXPECT_EQ(none.trials.back().index, 49u);  // the last grid point was tried
}

// Not a monotone step: what the documentation says happens, happens.
TEST(JammingPoint, NonMonotoneCasesBehaveAsDocumented) {
  const auto phi = grid();  // stride 20
  const std::size_t step = 137;
  auto with_spike = [&](std::size_t spike) {
    return [&phi, step, spike](double p) {
      if (std::abs(p - phi[spike]) < 1e-12) return 0.05;  // a transiently jammed state
      return p >= phi[step] - 1e-12 ? 0.1 : 1e-6;
    };
  };
  // A spike between two coarse points below G_th (indices 40 and 60) is not seen.
  const JammingPointResult missed = find_jamming_point(phi, with_spike(53));
  EXPECT_EQ(missed.index, step);
  for (const JammingTrial& t : missed.trials) EXPECT_NE(t.index, 53u);
  // A spike inside the bracket (120, 140) is the smallest phi above G_th there: it is reported,
  // and the confirming points just above it (126, 127) show that the step is not monotone.
  const JammingPointResult spike = find_jamming_point(phi, with_spike(125));
  EXPECT_EQ(spike.index, 125u);
  EXPECT_FALSE(spike.step_confirmed);
  EXPECT_NE(spike.message.find("not a monotone step"), std::string::npos) << spike.message;

  // Noise on the jammed branch that dips below G_th just above phi_c is flagged too.
  testing::Noise noise(3);
  auto noisy = [&](double p) {
    if (std::abs(p - phi[step + 1]) < 1e-12) return 5e-4;  // a dip right above phi_c
    return p >= phi[step] - 1e-12 ? 0.1 * (1.0 + 0.1 * noise.normal()) : 1e-6;
  };
  const JammingPointResult dip = find_jamming_point(phi, noisy);
  EXPECT_EQ(dip.index, step);
  EXPECT_FALSE(dip.step_confirmed);
}

TEST(JammingPoint, OptionsAndBadInput) {
  const auto phi = grid(100);
  Step g{phi, 63};
  JammingScanOptions options;
  options.coarse_stride = 1;  // a plain ascending scan
  options.confirm_above = 0;
  const JammingPointResult r = find_jamming_point(phi, std::ref(g), options);
  EXPECT_EQ(r.index, 63u);
  EXPECT_EQ(r.trials.size(), 64u);

  std::vector<double> unsorted = {0.80, 0.81, 0.805};
  EXPECT_THROW((void)find_jamming_point(unsorted, std::ref(g)), std::invalid_argument);
  EXPECT_THROW((void)find_jamming_point({}, std::ref(g)), std::invalid_argument);
  auto nan = [](double) { return std::nan(""); };
  EXPECT_THROW((void)find_jamming_point(phi, nan), std::runtime_error);
}

TEST(JammingPoint, PhiCErrorIsTheStepBelowOverRootTwelve) {
  // A uniform distribution over the step below phi_c: sd = step / sqrt(12).
  const std::vector<double> grid = {0.80, 0.81, 0.8101, 0.8103, 0.8106};
  EXPECT_DOUBLE_EQ(phi_c_grid_error(grid, 2), (0.8101 - 0.81) / std::sqrt(12.0));
  EXPECT_DOUBLE_EQ(phi_c_grid_error(grid, 4), (0.8106 - 0.8103) / std::sqrt(12.0));
  EXPECT_DOUBLE_EQ(phi_c_grid_error(grid, 0), (0.81 - 0.80) / std::sqrt(12.0))
      << "the first: the step above";
  EXPECT_TRUE(std::isnan(phi_c_grid_error(std::vector<double>{0.8}, 0)));
  EXPECT_THROW((void)phi_c_grid_error(grid, 5), std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
