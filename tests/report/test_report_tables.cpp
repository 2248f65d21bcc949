// The report's tables (report/ReportTables.h): what the report reads goes out as text and comes
// back as the same doubles, bit for bit, and the page rendered from them is the page rendered
// from the rows themselves; a table of another layout is refused, naming where.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "report/ReportTables.h"

namespace fj::report {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Shear shear(const std::string& key, double phi, double gamma0, std::vector<double> cycles) {
  Shear s;
  s.key = key, s.sample = "sample-" + key;
  s.mu = 0.01, s.phi = phi, s.gamma0 = gamma0, s.omega = 2e-3;
  s.cycle_g = std::move(cycles);
  s.g = s.cycle_g.empty() ? NAN : s.cycle_g.back();
  s.g_loss = 1.0 / 3.0;
  return s;
}

ReportInput sample_input() {
  ReportInput in;
  in.header = {"quick", "2026-12-25", "500", "abcdef012345 (dirty)", 42};
  ReportData& d = in.data;
  d.linear_regime_phi = 0.87;
  d.omega_mu = 1.0;
  d.methods.n = 500, d.methods.omega = 2e-3, d.methods.phi_c = "static", d.methods.g_lin = "static";
  d.methods.delta_phi = 1e-4, d.methods.t_relax_min = 1.0;  // phi_c_gamma0 stays NaN
  d.linear_regime = {shear("a", 0.87, 1e-6, {0.3, 0.31, 0.3100000000000001}),
            shear("b", 0.87, 1e-2, {0.1, 0.09, 0.089})};
  d.linear_regime[1].mu = 0.0;
  d.loops = {shear("c", 0.87, 1e-6, {0.2, 0.2})};
  d.loops[0].loop_strain = {0.0, 5e-7, 1e-6};
  d.loops[0].loop_stress = {0.0, -1.5e-300, std::numeric_limits<double>::denorm_min()};
  d.jump = {shear("d", 0.8447, 1e-8, {})};
  d.shears = {d.linear_regime[0], d.linear_regime[1], d.loops[0], d.jump[0]};
  d.statics = {{"lin", "sample-a", 0.01, 0.8447, 0.339, 0.341, 16, 0, false},
               {"lin", "sample-a", 0.01, 0.8446, 0.011, 0.045, 711, 1, true}};
  Phic p;
  p.key = "phic", p.sample = "sample-a", p.mu = 0.01, p.phi_c = 0.8447, p.z0 = 3.94;
  p.t_relax_min = 1, p.phi_c_error = 1e-4 / std::sqrt(12.0), p.g_th = 1e-3;
  p.rule = "rest 0.001/1e-08", p.disks = 500, p.relax_per_step = INFINITY;
  d.mu_phic = {p};
  d.jump_phic = {p};
  Scaling s;
  s.key = "scaling", s.b1 = 1.2, s.b1_error = 0.06, s.converged = true, s.used = 2, s.points = 2;
  s.point_mu = {0.01, 1.0}, s.point_reason = {0, 1}, s.point_g_frictionless = {NAN, 0.2};
  s.point_sample = {"sample-a", "sample-b"}, s.point_phi = {0.8457, 0.8357};
  s.point_dphi = {1e-3, 2e-4}, s.point_gamma0 = {1e-6, 1e-3}, s.point_f = {0.98, 0.31};
  d.scaling = s;
  G0Dz g;
  g.key = "g0";
  g.per_mu = {{0.01, 5, 2, 0.8447, 3.94, 0.01, 0.34, 0.005, 0.47, 0.05, 3, true}};
  g.line = {NAN, NAN, NAN, NAN, NAN, 0};
  g.used = {{"sample-a", 0.01, 0.8457}};
  d.g0 = g;
  d.finite_size.samples = {{1000, 0.01, 0.8423}, {4000, 0.01, 0.8447}};
  d.finite_size.fits = {{1000, 0.01, 3.95, NAN, 0.33, 0.01, 0.5, 0.1, true, 1, 2}};
  return in;
}

TEST(ReportTables, EveryNumberComesBackBitForBit) {
  const ReportInput in = sample_input();
  const ReportInput back = from_tables(to_tables(in));
  EXPECT_EQ(to_tables(back), to_tables(in));
  EXPECT_EQ(back.header.commits, "abcdef012345 (dirty)");
  EXPECT_EQ(back.header.artifacts, 42u);
  ASSERT_EQ(back.data.linear_regime.size(), 2u);
  EXPECT_TRUE(same_bits(back.data.linear_regime[0].cycle_g[2], 0.3100000000000001));
  EXPECT_TRUE(same_bits(back.data.linear_regime[0].g_loss, 1.0 / 3.0));
  EXPECT_TRUE(same_bits(back.data.loops[0].loop_stress[1], -1.5e-300));
  EXPECT_TRUE(same_bits(back.data.loops[0].loop_stress[2], std::numeric_limits<double>::denorm_min()));
  EXPECT_TRUE(back.data.jump[0].cycle_g.empty());
  EXPECT_TRUE(std::isnan(back.data.jump[0].g));
  EXPECT_TRUE(std::isnan(back.data.methods.phi_c_gamma0));
  EXPECT_TRUE(std::isinf(back.data.mu_phic[0].relax_per_step));
  EXPECT_EQ(back.data.linear_regime_phi, 0.87);
  EXPECT_FALSE(back.data.jump_mu.has_value());
  EXPECT_TRUE(back.data.statics[1].unjammed_by_rule);
  EXPECT_EQ(back.data.statics[1].status, 1);
  ASSERT_TRUE(back.data.scaling.has_value());
  EXPECT_EQ(back.data.scaling->point_sample[1], "sample-b");
  EXPECT_TRUE(std::isnan(back.data.scaling->point_g_frictionless[0]));
  ASSERT_TRUE(back.data.g0.has_value());
  EXPECT_TRUE(back.data.g0->per_mu[0].converged);
  EXPECT_EQ(back.data.finite_size.samples[1].n, 4000);
}

TEST(ReportTables, ThePageFromTheTablesIsThePageFromTheRows) {
  const ReportInput in = sample_input();
  EXPECT_EQ(report_text(from_tables(to_tables(in))), report_text(in));
}

TEST(ReportTables, AnInputWithoutFitsKeepsNoFits) {
  ReportInput in = sample_input();
  in.data.scaling.reset();
  in.data.g0.reset();
  const ReportInput back = from_tables(to_tables(in));
  EXPECT_FALSE(back.data.scaling.has_value());
  EXPECT_FALSE(back.data.g0.has_value());
}

TEST(ReportTables, ATextHoldingASeparatorIsNeverWritten) {
  ReportInput in = sample_input();
  in.data.linear_regime[0].sample = "a\tb";
  EXPECT_THROW(to_tables(in), std::logic_error);
}

TEST(ReportTables, WhatDoesNotFitTodaysLayoutIsRefusedNamingWhere) {
  const ReportTables good = to_tables(sample_input());
  auto message = [](const ReportTables& t) {
    try {
      from_tables(t);
    } catch (const TableError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  ReportTables t = good;
  t.erase("statics");
  EXPECT_EQ(message(t), "report table statics.tsv is missing");
  t = good;
  t["methods"].replace(0, 1, "n");  // "N" -> "n": another layout's column
  EXPECT_NE(message(t).find("report table methods.tsv, line 1: columns"), std::string::npos) << message(t);
  t = good;
  t["linear_regime_shears"] += "only\ttwo\n";
  EXPECT_NE(message(t).find("report table linear_regime_shears.tsv, line 4: 2 fields"), std::string::npos) << message(t);
  t = good;
  const std::size_t at = t["mu_phic"].find("0.8447");
  t["mu_phic"].replace(at, 6, "0.84x7");
  EXPECT_NE(message(t).find("report table mu_phic.tsv, line 2, column phi_c: '0.84x70000000000001' is not a number"),
            std::string::npos) << message(t);
  t = good;
  t["header"] += t["header"].substr(t["header"].find('\n') + 1);
  EXPECT_EQ(message(t), "report table header.tsv holds 2 rows, not 1");
  t = good;
  const std::size_t flag = t["statics"].rfind("\t1\n");
  t["statics"].replace(flag, 3, "\tyes\n");
  EXPECT_NE(message(t).find("column unjammed_by_rule: 'yes' is not 0 or 1"), std::string::npos) << message(t);
}

}  // namespace
}  // namespace fj::report
