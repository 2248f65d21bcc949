// Where each deviation points (report/Attribution.h): each of the three causes is named when,
// and only when, its table says so.

#include <gtest/gtest.h>

#include "report/Attribution.h"
#include "report/Verdict.h"

namespace fj::report {
namespace {

ClaimRow deviating(const std::string& quantity, RestsOn rests_on = {}) {
  return {quantity, "paper", "ours", deviates("outside"), "how", {}, "phi_c from the stiffness matrix",
          std::move(rests_on)};
}

analysis::SizePoint at(std::int64_t n, double phi_c) {
  analysis::SizePoint p;
  p.n = n;
  p.mu = 0.01;
  p.samples = 2;
  p.phi_c = phi_c;
  p.phi_c_error = 1e-4;
  return p;
}

ProtocolRow trelax(double t, double phi_c, double mu = 0.01, std::size_t samples = 4) {
  ProtocolRow r;
  r.mu = mu;
  r.t_relax_min = t;
  r.samples = samples;
  r.phi_c = phi_c;
  r.phi_c_spread = 2e-4;
  return r;
}

StaticComparison state(double relative) {
  StaticComparison s;
  s.mu = 0.01;
  s.phi = 0.86;
  s.status = 0;
  s.relative = relative;
  return s;
}

std::string points_to(double phi_c_4000, double phi_c_slow, double relative) {
  const ReportData d;
  const std::vector<ClaimRow> claims = {deviating("[3,5] phi_c(mu = 0.01)", {{"phi_c"}, {0.01}}),
                                        {"[5] Z0 falls", "", "", reproduced(), "", {}, "", {}}};
  const auto rows = attribute(claims, d, {trelax(5, 0.834), trelax(20, phi_c_slow)},
                              {state(relative)}, {at(2000, 0.834), at(4000, phi_c_4000)});
  EXPECT_EQ(rows.size(), 1u) << "only deviating rows";
  return rows.empty() ? "" : rows.front().points_to;
}

TEST(Attribution, NamesWhatTheTablesShow) {
  EXPECT_EQ(points_to(0.834, 0.834, 0.01), "none of the three");
  EXPECT_EQ(points_to(0.838, 0.834, 0.01), "finite size");   // 4e-3 = 28σ between N = 2000, 4000
  EXPECT_EQ(points_to(0.834, 0.836, 0.01), "protocol");      // 2e-3 = 14σ, dof 3: 2σ is 3.3σ
  EXPECT_EQ(points_to(0.834, 0.834, 0.5), "method");         // dynamic 50% off the static limit
  EXPECT_EQ(points_to(0.838, 0.836, 0.5), "finite size, protocol, method");
}

// Issue 21: two samples per protocol are one degree of freedom; a 10σ shift is inside the 2σ
// interval (Student-t, 13.97σ), where "above two spreads" read it as a dependence.
// Issue 37: with one sample per N the cell read "phi_c(mu = 0.01) no error; ...: within errors",
// two things at once. A change without an error is not judged, and the cell says so.
TEST(Attribution, AFiniteSizeChangeWithoutAnErrorIsNotJudged) {
  analysis::SizePoint a = at(2000, 0.834), b = at(4000, 0.835);
  a.samples = b.samples = 1;
  a.phi_c_error = b.phi_c_error = NAN;
  const std::vector<ClaimRow> claims = {deviating("[3,5] phi_c(mu = 0.01)", {{"phi_c"}, {0.01}})};
  const auto rows = attribute(claims, ReportData{}, {}, {}, {a, b});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NE(rows.front().finite_size.text.find("no error: not judged (one sample per N: no error)"), std::string::npos)
      << rows.front().finite_size.text;
  EXPECT_EQ(rows.front().finite_size.text.find("within errors"), std::string::npos) << rows.front().finite_size.text;
}

TEST(Attribution, TwoSamplesPerProtocolAreOneDegreeOfFreedom) {
  const std::vector<ClaimRow> claims = {deviating("[3,5] phi_c(mu = 0.01)", {{"phi_c"}, {0.01}})};
  const auto rows = attribute(claims, ReportData{}, {trelax(5, 0.834, 0.01, 2), trelax(20, 0.836, 0.01, 2)},
                              {}, {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].points_to, "none of the three") << rows[0].protocol.text;
  EXPECT_NE(rows[0].protocol.text.find("2σ at dof 1: 13.97σ): not resolved"), std::string::npos)
      << rows[0].protocol.text;
}

// Issue 21: the method's median was over every rigid state at the claim's mu, not over the
// states the claim uses (Fig 4's were not even in the table).
TEST(Attribution, MethodMedianIsOverTheStatesTheClaimUses) {
  ClaimRow c = deviating("[4] scaling exponent b1", {{"phi_c"}, {0.01}});
  c.states = {{"s1", 0.841}};
  StaticComparison near = state(0.5), far = state(0.001), other = state(0.002);
  near.sample = far.sample = other.sample = "s1";
  near.phi = 0.841, far.phi = 0.86, other.phi = 0.87;
  const auto rows = attribute({c}, ReportData{}, {}, {near, far, other}, {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].points_to, "method") << rows[0].method.text;
  EXPECT_NE(rows[0].method.text.find("over 1 rigid states the claim uses"), std::string::npos) << rows[0].method.text;
}

// A state stopped at the pressure floor is not at rest: its G_static is no static limit to
// judge the method by, even when its stiffness matrix is rigid.
TEST(Attribution, MethodMedianLeavesOutStatesUnjammedByTheRule) {
  ClaimRow c = deviating("[4] scaling exponent b1", {{"phi_c"}, {0.01}});
  c.states = {{"s1", 0.841}, {"s1", 0.86}};
  StaticComparison floor = state(0.9), rest = state(0.001);
  floor.sample = rest.sample = "s1";
  floor.phi = 0.841, rest.phi = 0.86;
  floor.unjammed_by_rule = true;
  const auto rows = attribute({c}, ReportData{}, {}, {floor, rest}, {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].points_to, "none of the three") << rows[0].method.text;
  EXPECT_NE(rows[0].method.text.find("over 1 rigid states the claim uses"), std::string::npos) << rows[0].method.text;
}

TEST(Attribution, FixedPhiClaimsAreNotTestedByThePhiCTables) {
  ReportData d;
  d.linear_regime_phi = 0.86;
  const auto rows = attribute({deviating("[1] G(mu>0)/G(mu=0) falls toward 1 as gamma0 grows (nonlinear regime)")}, d,
                              {trelax(5, 0.80), trelax(20, 0.84)}, {state(0.01)},
                              {at(2000, 0.80), at(4000, 0.84)});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].points_to, "none of the three");
  EXPECT_NE(rows[0].protocol.text.find("not tested"), std::string::npos);
  EXPECT_NE(rows[0].finite_size.text.find("not in the table"), std::string::npos);
  EXPECT_TRUE(attribution_section({}).empty());
  EXPECT_NE(attribution_section(rows).find("## Where each deviation points"), std::string::npos);
}

TEST(Attribution, AClaimOverEveryMuReadsEveryMuOfTheProtocolTable) {
  const ReportData d;
  const std::vector<ProtocolRow> protocol = {trelax(5, 0.834, 0.01), trelax(20, 0.834, 0.01),
                                             trelax(5, 0.80, 1.0), trelax(20, 0.81, 1.0)};
  const auto every = attribute({deviating("[7] exponent a", {{"a", "phi_c"}, {}, true})}, d, protocol,
                               {}, {});
  ASSERT_EQ(every.size(), 1u);
  EXPECT_EQ(every[0].points_to, "protocol") << every[0].protocol.text;  // mu = 1 moves 0.01
  const auto one = attribute({deviating("[3,5] phi_c(mu = 0.01)", {{"phi_c"}, {0.01}})}, d, protocol,
                             {}, {});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].points_to, "none of the three") << one[0].protocol.text;
}

}  // namespace
}  // namespace fj::report
