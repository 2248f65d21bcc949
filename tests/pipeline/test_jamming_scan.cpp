// find_phic's scan under the rule of rest: a state the rule classed unjammed is below phi_c
// whatever its G, and is not sheared (pipeline/runs/JammingScan.h). The rows are those of the N = 4000
// mu = 0.01 compression of docs/rest.md in kind: floor states whose stiffness matrix finds a
// tenuous network (G above G_th) just below the first balanced state.

#include <gtest/gtest.h>

#include <set>

#include "dem/Rest.h"
#include "pipeline/runs/JammingScan.h"

namespace fj::pipeline {
namespace {

constexpr double kUnjammed = static_cast<double>(dem::RestClass::kUnjammed);
constexpr double kBalanced = static_cast<double>(dem::RestClass::kBalanced);

// 20 states 0.8430, 0.8431, ...: unjammed with G = 0 up to 0.8443, unjammed with a tenuous
// network (G = 5e-3 > G_th) at 0.8444-0.8446, balanced with G = 0.3 from 0.8447 on.
CompressInput onset(const std::string& rule) {
  CompressInput in;
  in.relax_rule = rule;
  for (int k = 0; k < 20; ++k) {
    CompressRow row;
    row.phi = 0.8430 + 1e-4 * k;
    row.rest_class = k < 17 ? kUnjammed : kBalanced;
    in.index.push_back(row);
  }
  return in;
}
double g_of(std::size_t k) { return k < 14 ? 0.0 : k < 17 ? 5e-3 : 0.3; }

TEST(JammingScan, UnderTheRuleOfRestTheFirstBalancedStateIsPhiCAndNoUnjammedStateIsSheared) {
  const CompressInput in = onset("rest");
  for (const std::size_t stride : {std::size_t{1}, std::size_t{0}}) {  // static, dynamic scans
    std::set<std::size_t> called;
    const JammingScan scan = scan_jamming_point(
        in,
        [&](std::size_t k) {
          called.insert(k);
          return g_of(k);
        },
        {.g_threshold = 1e-3, .coarse_stride = stride});
    ASSERT_TRUE(scan.point.found) << scan.point.message;
    EXPECT_EQ(scan.point.index, 17u) << "stride " << stride;
    EXPECT_DOUBLE_EQ(scan.point.phi_c, in.index[17].phi);
    for (const std::size_t k : called) EXPECT_GE(k, 17u) << "an unjammed state was sheared";
    EXPECT_GT(scan.unjammed_by_rule, 0u);
    EXPECT_NE(scan.point.message.find("classed unjammed"), std::string::npos) << scan.point.message;
    // The trials say what the scan used: 0 for the states the rule put below.
    for (const auto& t : scan.point.trials)
      if (t.index < 17) EXPECT_EQ(t.g, 0.0) << t.phi;
  }
}

TEST(JammingScan, ACompressionUnderTheColdRuleIsScannedByItsGAlone) {
  // The cold rule records no class; even a class in the index is not its to read.
  const CompressInput in = onset("cold");
  const JammingScan scan =
      scan_jamming_point(in, g_of, {.g_threshold = 1e-3, .coarse_stride = 1});
  ASSERT_TRUE(scan.point.found);
  EXPECT_EQ(scan.point.index, 14u);
  EXPECT_EQ(scan.unjammed_by_rule, 0u);
  EXPECT_FALSE(unjammed_by_rule(in, 0));
  EXPECT_TRUE(unjammed_by_rule(onset("rest"), 0));
  EXPECT_THROW(unjammed_by_rule(in, 20), std::out_of_range);
}

TEST(JammingScan, ARestCompressionWithoutAnyBalancedStateDoesNotJam) {
  CompressInput in = onset("rest");
  for (auto& row : in.index) row.rest_class = kUnjammed;
  const JammingScan scan =
      scan_jamming_point(in, g_of, {.g_threshold = 1e-3, .coarse_stride = 1});
  EXPECT_FALSE(scan.point.found);
  EXPECT_EQ(scan.unjammed_by_rule, 20u);
}

}  // namespace
}  // namespace fj::pipeline
