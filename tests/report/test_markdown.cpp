// The Markdown table and page.

#include <gtest/gtest.h>

#include <cmath>

#include "report/FiniteSizeSection.h"
#include "report/Markdown.h"

namespace fj::report {
namespace {

TEST(Markdown, TableEscapesPipesAndPadsShortRows) {
  const std::string t = table({"a", "b"}, {{"x|y", "1"}, {"z"}});
  EXPECT_EQ(t, "| a | b |\n|---|---|\n| x\\|y | 1 |\n| z |   |\n");
}

TEST(Markdown, PageHasHeaderTablesAndKeys) {
  ClaimRow r{"[4] b1", "1.00 ± 0.02", "1.01 ± 0.01", reproduced("0.4 sigma"), "fit_scaling",
             {std::string(64, 'f')}, "", {}};
  const std::string page = render({"smoke", "2026-01-01", "64", "abc", 1}, {r}, {});
  EXPECT_NE(page.find("preset: smoke"), std::string::npos);
  EXPECT_NE(page.find("| [4] b1 | 1.00 ± 0.02 | 1.01 ± 0.01 | reproduced (0.4 sigma) | as the paper |"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("| `coverage` | 0.9545 |"), std::string::npos) << "the thresholds table";
  EXPECT_NE(page.find("`ffffffffffff`"), std::string::npos);
  EXPECT_EQ(page.find(std::string(13, 'f')), std::string::npos);
  EXPECT_NE(page.find("Not run in this preset"), std::string::npos);
}

// The protocol table's last column: the tau relaxed per step below phi_c ("none" when no sample
// has a saved state below its phi_c), and the sentence that points to the protocol figure.
TEST(Markdown, ProtocolTableShowsTheRelaxationPerStep) {
  ProtocolRow fire;
  fire.disks = 500, fire.mu = 0.1, fire.t_relax_min = 100, fire.rule = "fire 0.001/1e-08";
  fire.samples = 2, fire.phi_c = 0.8312, fire.phi_c_spread = 0.0011, fire.z0 = 3.5;
  fire.relax_per_step = 61.25;
  ProtocolRow none = fire;
  none.rule = "cold";
  none.relax_per_step = NAN;
  const std::string page = render({"quick", "2026-01-01", "500", "abc", 1}, {}, {fire, none});
  EXPECT_NE(page.find("| Z0 (mean ± spread) | tau per step below phi_c |"), std::string::npos) << page;
  EXPECT_NE(page.find("| 500 | 0.1 | fire 0.001/1e-08 | 100 | 2 | 0.8312 ± 0.0011 | 3.5 ± 0 | 61.25 |"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("| 500 | 0.1 | cold | 100 | 2 | 0.8312 ± 0.0011 | 3.5 ± 0 | none |"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("The figure `protocol`"), std::string::npos) << page;
}

// Issue 21: the static-vs-dynamic table says per shear whether it converged over its last two
// cycles; the start-up is never compared, so two cycles cannot tell.
TEST(Markdown, StaticTableSaysWhetherEachShearConverged) {
  auto row = [](std::vector<double> cycles, double phi) {
    StaticComparison c;
    c.sample = std::string(64, 'a');
    c.mu = 0.01, c.phi = phi, c.gamma0 = 1e-7, c.omega = 2e-3, c.g_static = 0.34;
    c.cycle_g = std::move(cycles);
    return c;
  };
  const std::string page =
      render({"quick", "2026-01-01", "500", "abc", 1}, {}, {},
             {row({0.78, 0.41, 0.34}, 0.84), row({0.40, 0.3649, 0.3641}, 0.842), row({41.3, 0.069}, 0.87)});
  EXPECT_NE(page.find("| 0.78, 0.41, 0.34 | no |"), std::string::npos) << page;     // 0.07 > 0.05 x 0.34
  EXPECT_NE(page.find("| 0.4, 0.3649, 0.3641 | yes |"), std::string::npos) << page;  // 8e-4 <= 0.018
  EXPECT_NE(page.find("| 41.3, 0.069 | not known (2 cycles) |"), std::string::npos) << page;
}

// A state the rule of rest classed unjammed can have a rigid stiffness matrix (a network stopped
// at the pressure floor): the table says both, so that its G_static is not read as at rest.
TEST(Markdown, StaticTableMarksAStateUnjammedByTheRule) {
  StaticComparison c;
  c.sample = std::string(64, 'a');
  c.mu = 0.01, c.phi = 0.8446, c.gamma0 = 1e-6, c.omega = 2e-3, c.g_static = 0.0115;
  c.cycle_g = {0.0, 0.0, 0.0};
  c.unjammed_by_rule = true;
  StaticComparison at_rest = c;
  at_rest.phi = 0.8447;
  at_rest.unjammed_by_rule = false;
  const std::string page = render({"n4000", "2026-01-01", "4000", "abc", 1}, {}, {}, {c, at_rest});
  EXPECT_NE(page.find("| 0.8446 | 1e-06 | 0.002 |"), std::string::npos) << page;
  EXPECT_NE(page.find("| rigid (unjammed by the rule) |"), std::string::npos) << page;
  EXPECT_EQ(page.find("unjammed by the rule) |", page.find("| 0.8447 |")), std::string::npos) << page;
}

}  // namespace
}  // namespace fj::report

// The finite-size section: a row per (quantity, mu at every N), the change between the two
// largest N judged by the report's Student-t rule at its dof, and a mu that one N lacks left out.
namespace fj::report {
namespace {

analysis::SizePoint size_point(std::int64_t n, double mu, double phi_c, double phi_c_error, double g0,
                               std::size_t samples = 8) {
  analysis::SizePoint p;
  p.n = n, p.mu = mu, p.samples = samples, p.phi_c = phi_c, p.phi_c_error = phi_c_error;
  p.fit_samples = static_cast<double>(samples), p.fit_dof = 20;
  p.z0 = 3.5, p.z0_error = 0.1, p.g0 = g0, p.g0_error = 0.001, p.a = 0.5, p.a_error = 0.05;
  p.converged = true;
  return p;
}

TEST(FiniteSizeSection, JudgesTheChangeBetweenTheTwoLargestN) {
  const std::string s = finite_size_section({
      size_point(500, 0.01, 0.830, 0.001, 0.050), size_point(1000, 0.01, 0.835, 0.001, 0.051),
      size_point(4000, 0.01, 0.840, 0.001, 0.0515),  // phi_c: 0.005 / 0.0014 = 3.5 sigma
      size_point(500, 0.5, 0.800, 0.001, 0.01),       // not at every N: left out
  });
  EXPECT_NE(s.find("| N = 500 | N = 1000 | N = 4000 |"), std::string::npos) << s;
  EXPECT_NE(s.find("| phi_c | 0.01 |"), std::string::npos) << s;
  EXPECT_EQ(s.find("| phi_c | 0.5 |"), std::string::npos) << s;
  EXPECT_NE(s.find("(3.536σ; 2σ at dof 7: 2.429σ): still moves with N"), std::string::npos) << s;
  // G0: 0.0005 against 0.0014: within errors; Z0 and a did not change at all.
  EXPECT_NE(s.find("(0.3536σ; 2σ at dof 20: 2.133σ): within errors"), std::string::npos) << s;
  EXPECT_NE(s.find("| a | 0.01 |"), std::string::npos) << s;
}

// Issue 21: with two samples the standard error has one degree of freedom, and 3.5σ is well
// inside the 2σ interval (Student-t, 13.97σ): it was read "still moves with N" at a flat 2σ.
TEST(FiniteSizeSection, TwoSamplesAreOneDegreeOfFreedom) {
  const std::string s = finite_size_section({size_point(1000, 0.01, 0.835, 0.001, 0.051, 2),
                                             size_point(4000, 0.01, 0.840, 0.001, 0.0515, 2)});
  EXPECT_NE(s.find("(3.536σ; 2σ at dof 1: 13.97σ): within errors"), std::string::npos) << s;
  EXPECT_EQ(s.find("): still moves with N"), std::string::npos) << s;
}

TEST(FiniteSizeSection, SaysSoWhenNotRun) {
  EXPECT_NE(finite_size_section({}).find("Not run in this preset"), std::string::npos);
  EXPECT_NE(finite_size_section({size_point(4000, 0.01, 0.84, 0.001, 0.05)}).find("Not run"),
            std::string::npos);
}

}  // namespace
}  // namespace fj::report
