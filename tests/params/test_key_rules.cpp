// The rules between keys (params/PipelineRules.cpp, issue 40): checked where params are loaded,
// each naming where every value it speaks of came from (file:line, --set, default).

#include <gtest/gtest.h>

#include "params/Params.h"
#include "products/Registry.h"

namespace fj::params {
namespace {

const std::string kCold = R"(preset: t
integrator:
  dt: 0.05
relax:
  t_relax_min: 10.0
generate:
  N: 64
  seeds: [1]
compress:
  mu: [0.01]
  delta_phi: 2.0e-3
  phi_max: 0.86
)";

// A preset of the rule of rest that carries its tolerances (as params/n4000.yaml does).
std::string rest_preset() {
  std::string text = kCold;
  const std::string line = "  t_relax_min: 10.0\n";
  text.replace(text.find(line), line.size(),
               line + "  rule: rest\n  force_tol: 1.0e-3\n  t_verify: 50.0\n");
  return text;
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets) {
  try {
    Params::parse(text, "t.yaml", sets, products::pipeline_schema());
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyRules, AKeyOfTheRuleOfRestUnderTheColdRuleIsRefusedNamingItsSource) {
  for (const std::string key : {"relax.force_tol=0.5", "relax.P_floor=1e-9", "relax.t_check=2",
                                "relax.t_verify=10", "relax.verify_rtol=1e-2",
                                "compress.coarse_delta_phi=4e-3"}) {
    const std::string e = error_of(kCold, {key});
    const std::string name = key.substr(0, key.find('='));
    EXPECT_NE(e.find("--set " + key + ": " + name + " is read only under relax.rule = rest, and "
                     "here relax.rule = cold (default)"),
              std::string::npos)
        << e;
  }
  // In the file: its line is named.
  const std::string e = error_of(kCold + "  fine_above: 0.02\n", {});
  EXPECT_NE(e.find("t.yaml:13: compress.fine_above is read only under a coarse schedule"),
            std::string::npos)
      << e;
  // Under the rule itself they are read, and fine.
  EXPECT_EQ(error_of(kCold, {"relax.rule=rest", "relax.force_tol=0.5"}), "");
  // fine_above under the rule of rest but without a coarse schedule reads nothing either.
  EXPECT_NE(error_of(kCold, {"relax.rule=rest", "compress.fine_above=0.02"})
                .find("compress.fine_above is read only under a coarse schedule"),
            std::string::npos);
  EXPECT_EQ(error_of(kCold, {"relax.rule=rest", "compress.coarse_delta_phi=4e-3",
                             "compress.fine_above=0.02"}),
            "");
  EXPECT_NE(error_of(kCold, {"relax.fire_dt_max=0.1"})
                .find("relax.fire_dt_max is read only under relax.method = fire"),
            std::string::npos);
}

// plan's protocol chains run --set relax.rule=cold on a preset (or a user's --set) of the rule of
// rest: its tolerances are carried unread, with a warning that says why. Without that switch on
// the command line they are refused (above).
TEST(KeyRules, APresetsRestKeysAreCarriedWithAWarningWhenTheCommandLineChoosesTheColdRule) {
  const Params p =
      Params::parse(rest_preset(), "t.yaml", {"relax.rule=cold"}, products::pipeline_schema());
  ASSERT_EQ(p.warnings().size(), 1u);
  EXPECT_EQ(p.warnings()[0],
            "t.yaml: relax.force_tol, relax.t_verify carried unread: the command line chose "
            "relax.rule = cold (--set relax.rule=cold)");
  EXPECT_TRUE(p.reads().empty()) << "the rules' reads are not the stage's";
  EXPECT_TRUE(
      Params::parse(rest_preset(), "t.yaml", {}, products::pipeline_schema()).warnings().empty());
  const Params user =
      Params::parse(rest_preset(), "t.yaml", {"relax.rule=cold", "relax.P_floor=1e-9"},
                    products::pipeline_schema());
  ASSERT_EQ(user.warnings().size(), 1u);
  EXPECT_EQ(user.warnings()[0].find("t.yaml: relax.force_tol, relax.P_floor, relax.t_verify carried"), 0u)
      << user.warnings()[0];
  // The file's own rule: refused.
  std::string cold_file = rest_preset();
  cold_file.replace(cold_file.find("rule: rest"), 10, "rule: cold");
  EXPECT_NE(error_of(cold_file, {}).find("t.yaml:7: relax.force_tol is read only under "
                                         "relax.rule = rest, and here relax.rule = cold (t.yaml:6)"),
            std::string::npos)
      << error_of(cold_file, {});
}

TEST(KeyRules, ACoarseStepOffTheFineGridNamesBothValuesAndTheirSources) {
  const std::string e =
      error_of(kCold, {"relax.rule=rest", "compress.coarse_delta_phi=3.0e-3"});
  EXPECT_NE(e.find("--set compress.coarse_delta_phi=3.0e-3: compress.coarse_delta_phi = 0.003 "
                   "(--set compress.coarse_delta_phi=3.0e-3) must be a whole multiple of "
                   "compress.delta_phi = 0.002 (t.yaml:11)"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(kCold, {"relax.rule=rest", "compress.coarse_delta_phi=6.0e-3"}), "");
}

TEST(KeyRules, FireUnderTheColdRuleIsRefusedNamingBothKeys) {
  const std::string e = error_of(kCold, {"relax.method=fire"});
  EXPECT_NE(e.find("relax.rule = cold (default) with relax.method = fire (--set "
                   "relax.method=fire)"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(kCold, {"relax.method=fire", "relax.rule=rest"}), "");
}

// relax.max_steps = 1 under the rule of rest failed later with "did not reach T < 1e-08 ... T =
// 9.95e-09": the cause was t_relax_min / dt = 200 steps.
TEST(KeyRules, AStepCapBelowTheMinimumRelaxationIsRefusedWithItsCause) {
  const std::string e = error_of(kCold, {"relax.max_steps=1"});
  EXPECT_NE(e.find("--set relax.max_steps=1: relax.max_steps = 1 (--set relax.max_steps=1) is "
                   "fewer than the 200 steps of relax.t_relax_min = 10 (t.yaml:5) at "
                   "integrator.dt = 0.05 (t.yaml:3)"),
            std::string::npos)
      << e;
  EXPECT_EQ(error_of(kCold, {"relax.max_steps=200"}), "");
  // Under the rule of rest the verification window counts too.
  EXPECT_NE(error_of(rest_preset(), {"relax.max_steps=500"})
                .find("fewer than the 1000 steps of relax.t_verify = 50 (t.yaml:"),
            std::string::npos);
}

TEST(KeyRules, TheSaveGridMustBeASpanAboveTheStart) {
  EXPECT_NE(error_of(kCold, {"generate.phi_I=0.9"})
                .find("t.yaml:12: compress.phi_max = 0.86 (t.yaml:12) must exceed generate.phi_I = "
                      "0.9 (--set generate.phi_I=0.9)"),
            std::string::npos)
      << error_of(kCold, {"generate.phi_I=0.9"});
  EXPECT_NE(error_of(kCold, {"compress.save_fine=[0.85, 0.83]"})
                .find("--set compress.save_fine=[0.85, 0.83]: compress.save_fine must be [lo, hi]"),
            std::string::npos);
  EXPECT_NE(error_of(kCold, {"compress.save_fine=[0.85]"}).find("(two values)"), std::string::npos);
}

}  // namespace
}  // namespace fj::params
