// The onset table (report/OnsetSection.h): one row per sample from its saved states' G_static,
// the window where states above and below G_th alternate, and the widest of them.

#include <gtest/gtest.h>

#include "report/OnsetSection.h"

namespace fj::report {
namespace {

void add(std::vector<StaticState>& out, const std::string& sample, double mu, double phi, double g) {
  StaticState s;
  s.key = "linear-" + sample;
  s.sample = sample;
  s.mu = mu;
  s.phi = phi;
  s.g = g;
  out.push_back(s);
}

Phic phic(const std::string& sample, double mu, double t_relax_min, double g_th) {
  Phic f;
  f.sample = sample;
  f.mu = mu;
  f.t_relax_min = t_relax_min;
  f.g_th = g_th;
  return f;
}

std::vector<StaticState> two_samples() {
  std::vector<StaticState> s;
  // Sample "a" (mu = 0.1): rigid at 0.830, unjammed again at 0.831, rigid for good from 0.832.
  for (auto [phi, g] : {std::pair{0.829, 0.0}, {0.830, 0.01}, {0.831, 0.0}, {0.832, 0.02}, {0.833, 0.03}})
    add(s, "a", 0.1, phi, g);
  // Sample "b" (mu = 0.01): a step at 0.835.
  for (auto [phi, g] : {std::pair{0.834, 0.0}, {0.835, 0.05}, {0.836, 0.06}}) add(s, "b", 0.01, phi, g);
  return s;
}

TEST(OnsetSection, OneRowPerSampleWithItsWindow) {
  const auto rows = onset_rows(two_samples(), {phic("a", 0.1, 20.0, 1e-3)}, 5.0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].sample, "b");  // by mu
  EXPECT_TRUE(rows[0].window.is_step());
  EXPECT_DOUBLE_EQ(rows[0].window.first, 0.835);
  EXPECT_DOUBLE_EQ(rows[0].t_relax_min, 5.0);  // no find_phic of its own: the figures'
  EXPECT_EQ(rows[1].sample, "a");
  EXPECT_DOUBLE_EQ(rows[1].window.first, 0.830);
  EXPECT_DOUBLE_EQ(rows[1].window.steady, 0.832);
  EXPECT_EQ(rows[1].window.states, 2u);
  EXPECT_EQ(rows[1].window.above, 1u);
  EXPECT_DOUBLE_EQ(rows[1].t_relax_min, 20.0);

  const std::string md = onset_section(rows);
  EXPECT_NE(md.find("## The onset of rigidity in each sample"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.1 | 20 | a | 0.83 | 0.832 | 0.002 | 1 of 2 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.01 | 5 | b | 0.835 | 0.835 | 0 (a step) | — | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("The widest window: 0.002 at mu = 0.1 (sample a)"), std::string::npos) << md;
}

TEST(OnsetSection, AWindowThatNeverClosesIsTheWidest) {
  std::vector<StaticState> s = two_samples();
  for (auto [phi, g] : {std::pair{0.80, 0.01}, {0.81, 0.0}}) add(s, "c", 1.0, phi, g);  // last below
  const auto rows = onset_rows(s, {phic("a", 0.1, 20.0, 1e-3)}, 20.0);
  ASSERT_EQ(rows.size(), 3u);
  const std::string md = onset_section(rows);
  EXPECT_NE(md.find("| 1 | 20 | c | 0.8 | never |"), std::string::npos) << md;
  EXPECT_NE(md.find("The widest window: never closed at mu = 1 (sample c)"), std::string::npos) << md;
}

TEST(OnsetSection, AStateTheRuleClassedUnjammedIsBelowGThWhateverItsG) {
  // Sample "r": creeping states stopped at the pressure floor, two with a G_static above G_th,
  // then the first balanced state. find_phic takes the floor states as below G_th, and so
  // does the table: a step at the balanced state, the two counted in the last column.
  std::vector<StaticState> s;
  for (auto [phi, g] : {std::pair{0.8453, 0.0}, {0.8454, 0.01}, {0.8455, 0.0}, {0.8456, 0.02}}) {
    add(s, "r", 0.01, phi, g);
    s.back().unjammed_by_rule = true;
  }
  for (auto [phi, g] : {std::pair{0.8457, 0.3}, {0.8458, 0.32}}) add(s, "r", 0.01, phi, g);
  const auto rows = onset_rows(s, {phic("r", 0.01, 1.0, 1e-3)}, 1.0);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].window.is_step());
  EXPECT_DOUBLE_EQ(rows[0].window.first, 0.8457);
  EXPECT_EQ(rows[0].rigid_at_floor, 2u);
  EXPECT_NE(onset_section(rows).find("| 0.01 | 1 | r | 0.8457 | 0.8457 | 0 (a step) | — | 2 |"),
            std::string::npos)
      << onset_section(rows);
  // Taken at their G_static instead, the same states would open a window [0.8454, 0.8456).
  for (auto& st : s) st.unjammed_by_rule = false;
  const auto by_g = onset_rows(s, {phic("r", 0.01, 1.0, 1e-3)}, 1.0);
  EXPECT_DOUBLE_EQ(by_g[0].window.first, 0.8454);
  EXPECT_DOUBLE_EQ(by_g[0].window.steady, 0.8456);
  EXPECT_EQ(by_g[0].rigid_at_floor, 0u);
}

TEST(OnsetSection, NothingWithoutAThreshold) {
  // The dynamic method records no G_th: no window can be drawn, and the report has no section.
  const auto rows = onset_rows(two_samples(), {phic("a", 0.1, 20.0, NAN)}, 20.0);
  EXPECT_TRUE(rows.empty());
  EXPECT_EQ(onset_section(rows), "");
}

}  // namespace
}  // namespace fj::report
