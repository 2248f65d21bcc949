// The jump fit (analysis/JumpFit.h) and the onset window (analysis/OnsetWindow.h) on synthetic
// G(phi) whose answer is known.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/JumpFit.h"
#include "analysis/OnsetWindow.h"

namespace fj::analysis {
namespace {

// dphi of the N = 4000 Fig 3 grid above phi_c = 0.8337 (0.835 ... 0.87).
const std::vector<double> kDphi = {0.0013, 0.0063, 0.0113, 0.0163, 0.0363};

TEST(JumpFit, FindsAStep) {
  std::vector<double> g, e;
  for (double d : kDphi) {
    g.push_back(0.3 + 0.5 * std::sqrt(d));
    e.push_back(0.003);
  }
  const JumpFitResult r = fit_jump(kDphi, g, e, 0.0004);
  EXPECT_NEAR(r.jump, 0.3, 0.02);
  EXPECT_LT(r.jump_error, 0.05);
  EXPECT_GT(r.delta, 4.0);  // the continuous alternative rejected
}

// The N = 4000 case: G ~ 0 at the first state above phi_c, then a steep concave rise. Unbounded,
// the best "jump" is a -> 0.05 with J far below 0 (J/G(top) = -5.6 was reported); a packing's
// G cannot step down at its onset, so J stays on its bound 0 and the continuous model, onset at
// phi_c, fits as well.
TEST(JumpFit, JumpIsNeverNegative) {
  const std::vector<double> g = {0.00035, 0.33, 0.39, 0.43, 0.50};
  std::vector<double> e(g.size(), 0.005);
  const JumpFitResult r = fit_jump(kDphi, g, e, 0.0004);
  EXPECT_GE(r.jump, 0.0);
  EXPECT_EQ(r.jump, 0.0);
  EXPECT_LE(r.delta, 4.0);  // not a rejection of the continuous model
}

TEST(JumpFit, ContinuousOnsetIsNotAJump) {
  std::vector<double> g, e;
  for (double d : kDphi) {
    g.push_back(2.0 * (d + 0.0002));
    e.push_back(0.0005);
  }
  const JumpFitResult r = fit_jump(kDphi, g, e, 0.0004);
  EXPECT_NEAR(r.jump, 0.0, 2.0 * r.jump_error + 1e-12);
  EXPECT_LT(r.delta, 4.0);
}

TEST(OnsetWindow, StepHasNoWindow) {
  const std::vector<double> phi = {0.830, 0.831, 0.832, 0.833, 0.834};
  const std::vector<double> g = {0.0, 0.0, 0.2, 0.25, 0.3};
  const OnsetWindow w = onset_window(phi, g, 1e-3);
  EXPECT_DOUBLE_EQ(w.first, 0.832);
  EXPECT_DOUBLE_EQ(w.steady, 0.832);
  EXPECT_TRUE(w.is_step());
  EXPECT_EQ(w.states, 0u);
}

// States above and below G_th alternate (the N = 4000, mu = 0.01 compressions): the window runs
// from the first state above to the one after the last state below, in any input order.
TEST(OnsetWindow, AlternatingOnset) {
  const std::vector<double> phi = {0.8340, 0.8336, 0.8337, 0.8338, 0.8339, 0.8341, 0.8342};
  const std::vector<double> g = {0.0, 0.0, 0.05, 0.0, 0.005, 0.30, 0.32};
  const OnsetWindow w = onset_window(phi, g, 1e-3);
  EXPECT_DOUBLE_EQ(w.first, 0.8337);
  EXPECT_DOUBLE_EQ(w.steady, 0.8341);
  EXPECT_FALSE(w.is_step());
  EXPECT_EQ(w.states, 4u);  // 0.8337, 0.8338, 0.8339, 0.8340
  EXPECT_EQ(w.above, 2u);
}

TEST(OnsetWindow, NeverSteadyOrNeverAbove) {
  const std::vector<double> phi = {0.1, 0.2, 0.3};
  const OnsetWindow never = onset_window(phi, std::vector<double>{0.0, 0.1, 0.0}, 1e-3);
  EXPECT_DOUBLE_EQ(never.first, 0.2);
  EXPECT_TRUE(std::isnan(never.steady));
  EXPECT_FALSE(never.is_step());
  EXPECT_EQ(never.states, 2u);
  const OnsetWindow none = onset_window(phi, std::vector<double>{0.0, NAN, 0.0}, 1e-3);
  EXPECT_TRUE(std::isnan(none.first));
  EXPECT_FALSE(none.is_step());
  EXPECT_THROW(onset_window(phi, std::vector<double>{0.0}, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace fj::analysis
