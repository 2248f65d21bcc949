// The one rule for the phi_c of a sample (pipeline/artifacts/SamplePhiC.h): its own find_phic, else the
// mean over the find_phic artifacts of its mu (flagged), else none.

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/SamplePhiC.h"

namespace fj::pipeline {
namespace {

PhicInput phic(const std::string& sample, double mu, double phi_c, double error = 0.0) {
  PhicInput p;
  p.phi_c_error = error;
  p.key = "phic-of-" + sample;
  p.sample = sample;
  p.mu = mu;
  p.phi_c = phi_c;
  return p;
}

const std::vector<PhicInput> kPhic = {phic("a", 0.01, 0.840), phic("b", 0.01, 0.844),
                                      phic("c", 0.1, 0.830), phic("d", 0.01, 0.842)};

TEST(SamplePhiC, TheSamplesOwnWhenGiven) {
  const SamplePhiC p = phi_c_of("b", 0.01, kPhic);
  EXPECT_TRUE(p.found());
  EXPECT_TRUE(p.own);
  EXPECT_EQ(p.samples, 1u);
  EXPECT_EQ(p.value, 0.844);
  // Its own even where another mu's artifacts come first.
  EXPECT_EQ(phi_c_of("c", 0.1, kPhic).value, 0.830);
}

TEST(SamplePhiC, ElseTheMeanOverItsMuFlaggedNotOwn) {
  const SamplePhiC p = phi_c_of("e", 0.01, kPhic);
  EXPECT_TRUE(p.found());
  EXPECT_FALSE(p.own);
  EXPECT_EQ(p.samples, 3u) << "a, b and d; c has another mu";
  EXPECT_EQ(p.value, (0.840 + 0.844 + 0.842) / 3.0);
  const SamplePhiC one = phi_c_of("f", 0.1, kPhic);
  EXPECT_FALSE(one.own);
  EXPECT_EQ(one.samples, 1u);
  EXPECT_EQ(one.value, 0.830);
}

TEST(SamplePhiC, NoneWithoutAFindPhicOfThatMu) {
  const SamplePhiC p = phi_c_of("e", 1.0, kPhic);
  EXPECT_FALSE(p.found());
  EXPECT_FALSE(p.own);
  EXPECT_TRUE(std::isnan(p.value));
  EXPECT_FALSE(phi_c_of("a", 0.01, std::vector<PhicInput>{}).found());
}

// The error: the own find_phic's (its grid step / sqrt 12); of a mean, the larger of the
// standard error over the samples and the largest grid error among them.
TEST(SamplePhiC, TheErrorIsTheOwnElseTheLargerOfStandardErrorAndGrid) {
  const std::vector<PhicInput> rows = {phic("a", 0.01, 0.840, 1e-4), phic("b", 0.01, 0.844, 2e-4),
                                       phic("c", 0.1, 0.830, 5e-3)};
  EXPECT_EQ(phi_c_of("b", 0.01, rows).error, 2e-4);
  // a and b: mean 0.842, standard error sqrt(((0.002)^2 + (0.002)^2) / 1 / 2) = 0.002 > 2e-4.
  const SamplePhiC spread = phi_c_of("e", 0.01, rows);
  EXPECT_NEAR(spread.error, 0.002, 1e-15);
  // One sample of mu = 0.1: no spread, its grid error.
  EXPECT_EQ(phi_c_of("e", 0.1, rows).error, 5e-3);
  // Two equal phi_c: no spread, the larger grid error.
  const std::vector<PhicInput> equal = {phic("a", 0.01, 0.842, 1e-4), phic("b", 0.01, 0.842, 3e-4)};
  EXPECT_EQ(phi_c_of("e", 0.01, equal).error, 3e-4);
  EXPECT_TRUE(std::isnan(phi_c_of("e", 1.0, rows).error)) << "none";
}

}  // namespace
}  // namespace fj::pipeline
