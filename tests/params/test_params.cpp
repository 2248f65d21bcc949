// Strict params: unknown keys, bad types, out-of-range values and unsafe names are refused with
// the file, line, key and allowed range; overrides and defaults; canonical resolved values.

#include <gtest/gtest.h>

#include "params/Params.h"
#include "store/CanonicalParams.h"

namespace fj::params {
namespace {

const std::string kBase = R"(preset: t
relax:
  t_relax_min: 10.0
generate:
  N: 64
  seeds: [1, 2]
compress:
  mu: [0.0, 0.01]
  phi_max: 0.86
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    Params::parse(text, "test.yaml", sets);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, LoadsTypedValuesAndDefaults) {
  const Params p = Params::parse(kBase, "test.yaml");
  EXPECT_EQ(p.integer("generate.N"), 64);
  EXPECT_EQ(p.real("relax.t_relax_min"), 10.0);
  EXPECT_EQ(p.reals("compress.mu"), (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(p.integers("generate.seeds"), (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(p.real("integrator.dt"), 0.05);  // default
  EXPECT_EQ(p.origin("integrator.dt"), "default");
  EXPECT_EQ(p.origin("generate.N"), "test.yaml:5");
  EXPECT_EQ(p.text("model.tangential_rule"), "frozen");
}

TEST(Params, UnknownKeyNamesFileLineAndTheClosestKey) {
  const std::string e = error_of(kBase + "compress_x: 1\nintegrator:\n  dtt: 0.01\n");
  EXPECT_NE(e.find("test.yaml:12: unknown key 'integrator.dtt'; did you mean 'integrator.dt'?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("test.yaml:10: unknown key 'compress_x'"), std::string::npos) << e;
}

TEST(Params, OutOfRangeValuesNameTheAllowedRange) {
  std::string text = kBase;
  text.replace(text.find("phi_max: 0.86"), 13, "phi_max: 0.99");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("test.yaml:9: compress.phi_max = 0.99 is out of range: allowed (0, 0.95)"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of(kBase, {"integrator.dt=0.5"}).find("allowed (0, 0.1]"), std::string::npos);
  EXPECT_NE(error_of(kBase, {"compress.mu=[0.1, -1]"}).find("has -1 out of range: allowed [0, inf)"),
            std::string::npos);
  EXPECT_NE(error_of(kBase, {"generate.N=63"}).find("must be even"), std::string::npos);
  EXPECT_NE(error_of(kBase, {"generate.N=sixty"}).find("is not an integer"), std::string::npos);
  EXPECT_NE(error_of(kBase, {"model.tangential_rule=lammps"}).find("is not one of: frozen, rescale"),
            std::string::npos);
}

TEST(Params, AnEmptyListIsAValueOnlyWhereTheSchemaSaysSo) {
  EXPECT_NE(error_of(kBase, {"compress.mu=[]"}).find("compress.mu = [] is an empty list"),
            std::string::npos);
  const Params p = Params::parse(kBase, "test.yaml", {"report.t_relax_min=[]"});
  EXPECT_TRUE(p.reals("report.t_relax_min").empty());
}

TEST(Params, EveryProblemIsReportedAtOnce) {
  const std::string e = error_of("preset: t\n", {"integrator.dt=-1"});
  EXPECT_NE(e.find("missing required key 'generate.N'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required key 'compress.mu'"), std::string::npos) << e;
  EXPECT_NE(e.find("integrator.dt = -1 is out of range"), std::string::npos) << e;
}

TEST(Params, NamesAreAFixedAlphabetSoNothingReachesAShell) {
  EXPECT_NE(error_of(kBase, {"preset=x; rm -rf results"}).find("is not a name"), std::string::npos);
  EXPECT_NE(error_of(kBase, {"preset=$(shell touch pwned)"}).find("is not a name"),
            std::string::npos);
  EXPECT_NE(error_of(kBase, {"integrator.dt=$(shell touch pwned)"}).find("is not a number"),
            std::string::npos);
}

TEST(Params, OverridesApplyAndUnknownOverridesAreRefused) {
  const Params p = Params::parse(kBase, "test.yaml", {"generate.N=128", "compress.mu=0.5"});
  EXPECT_EQ(p.integer("generate.N"), 128);
  EXPECT_EQ(p.reals("compress.mu"), (std::vector<double>{0.5}));
  EXPECT_EQ(p.origin("generate.N"), "--set generate.N=128");
  EXPECT_NE(error_of(kBase, {"generate.n=128"}).find("did you mean 'generate.N'?"),
            std::string::npos);
}

TEST(Params, ResolvedValuesAreCanonicalWhateverTheSpelling) {
  const Params a = Params::parse(kBase, "a.yaml");
  const Params b = Params::parse(
      "compress: {phi_max: 8.6e-1, mu: [0, 1e-2]}\ngenerate: {seeds: [1, 2], N: 64}\n"
      "relax: {t_relax_min: 1e1}\npreset: t\nintegrator: {dt: 5e-2}\n",
      "b.yaml");
  const std::vector<std::string> keys = {"generate.N", "relax.t_relax_min", "compress.mu",
                                         "integrator.dt", "compress.phi_max"};
  EXPECT_EQ(store::canonical_params(a.resolved(keys)), store::canonical_params(b.resolved(keys)));
  const Params c = Params::parse(kBase, "c.yaml", {"compress.phi_max=0.861"});
  EXPECT_NE(store::canonical_params(a.resolved(keys)), store::canonical_params(c.resolved(keys)));
}

TEST(Params, ThePresetsLoad) {
  for (const char* preset : {"smoke", "quick", "paper"}) {
    const Params p = Params::load(std::string(FJ_SOURCE_DIR) + "/params/" + preset + ".yaml");
    EXPECT_EQ(p.text("preset"), preset);
  }
}

}  // namespace
}  // namespace fj::params
