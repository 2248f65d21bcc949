// The relaxation per compression step below phi_c (pipeline/artifacts/RelaxationPerStep.h), which the
// protocol figure and the report's protocol table read, on compress indexes made by hand: the
// mean relax_time over [phi_c - 0.005, phi_c), else over every state below phi_c, else NaN.

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/artifacts/RelaxationPerStep.h"

namespace fj::pipeline {
namespace {

// A compress index of (phi, relax_time) rows, as put_compress_index stores them.
std::vector<CompressRow> index_of(const std::vector<std::pair<double, double>>& rows) {
  std::vector<CompressRow> out;
  for (const auto& [phi, t] : rows) {
    CompressRow r;
    r.phi = phi;
    r.relax_time = t;
    out.push_back(r);
  }
  return out;
}

// A compression from 0.80 by 0.001 (0.80, 0.801, ...) up to 0.85: relax_time 10 far below, a
// creep of 1000, 2000, ... in the five steps below phi_c = 0.84, 50 above it.
std::vector<CompressRow> creeping() {
  std::vector<std::pair<double, double>> rows;
  for (int k = 0; k <= 50; ++k) {
    const double phi = 0.80 + 0.001 * k;
    double t = 10.0;
    if (k >= 35 && k < 40) t = 1000.0 * (k - 34);  // 0.835 .. 0.839
    if (k >= 40) t = 50.0;                          // phi_c and above
    rows.emplace_back(phi, t);
  }
  return index_of(rows);
}

TEST(RelaxationPerStep, TheMeanOverTheStepsJustBelowPhiC) {
  const auto index = creeping();
  const double phi_c = index[40].phi;  // phi_c is a saved state of the same index
  // 0.835 .. 0.839: the five creeping steps (0.835 is exactly phi_c - 0.005, and counts).
  EXPECT_DOUBLE_EQ(relaxation_per_step(index, phi_c), (1000.0 + 2000 + 3000 + 4000 + 5000) / 5);
  // The state at phi_c and those above are not below it.
  auto more = index;
  more[40].relax_time = 1e9;
  more[50].relax_time = 1e9;
  EXPECT_DOUBLE_EQ(relaxation_per_step(more, phi_c), 3000.0);
  // A state 0.006 below is outside the window.
  more[34].relax_time = 1e9;
  EXPECT_DOUBLE_EQ(relaxation_per_step(more, phi_c), 3000.0);
}

TEST(RelaxationPerStep, ElseEveryStateBelowPhiC) {
  // Coarse saves far below and phi_c at the first fine one: nothing within 0.005 below.
  const auto index = index_of({{0.75, 100.0}, {0.76, 200.0}, {0.80, 400.0}, {0.801, 50.0}});
  EXPECT_DOUBLE_EQ(relaxation_per_step(index, 0.80), (100.0 + 200.0) / 2);
}

TEST(RelaxationPerStep, NaNWhenNoStateIsBelowPhiCOrNoneRecordedIt) {
  EXPECT_TRUE(std::isnan(relaxation_per_step(index_of({{0.80, 5.0}, {0.81, 5.0}}), 0.80)));
  EXPECT_TRUE(std::isnan(relaxation_per_step({}, 0.80)));
  EXPECT_TRUE(std::isnan(relaxation_per_step(creeping(), NAN))) << "no phi_c: nothing below it";
  // An index written before relax_time was recorded (NaN) has no relaxation to show, and a NaN
  // row among recorded ones is left out, not averaged in.
  EXPECT_TRUE(std::isnan(relaxation_per_step(index_of({{0.79, NAN}, {0.80, 5.0}}), 0.80)));
  EXPECT_DOUBLE_EQ(
      relaxation_per_step(index_of({{0.797, NAN}, {0.798, 30.0}, {0.799, 10.0}, {0.80, 5.0}}), 0.80),
      20.0);
}

}  // namespace
}  // namespace fj::pipeline
