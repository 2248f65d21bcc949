// Strict params: unknown keys, bad types, out-of-range values and unsafe names are refused with
// the file, line, key and allowed range; overrides and defaults; canonical resolved values.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/TempDir.h"
#include "params/Params.h"
#include "products/Registry.h"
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
    Params::parse(text, "test.yaml", sets, products::pipeline_schema());
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, LoadsTypedValuesAndDefaults) {
  const Params p = Params::parse(kBase, "test.yaml", {}, products::pipeline_schema());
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
  const Params p =
      Params::parse(kBase, "test.yaml", {"report.t_relax_min=[]"}, products::pipeline_schema());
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
  const Params p = Params::parse(kBase, "test.yaml", {"generate.N=128", "compress.mu=0.5"},
                                 products::pipeline_schema());
  EXPECT_EQ(p.integer("generate.N"), 128);
  EXPECT_EQ(p.reals("compress.mu"), (std::vector<double>{0.5}));
  EXPECT_EQ(p.origin("generate.N"), "--set generate.N=128");
  EXPECT_NE(error_of(kBase, {"generate.n=128"}).find("did you mean 'generate.N'?"),
            std::string::npos);
}

TEST(Params, ResolvedValuesAreCanonicalWhateverTheSpelling) {
  const Params a = Params::parse(kBase, "a.yaml", {}, products::pipeline_schema());
  const Params b = Params::parse(
      "compress: {phi_max: 8.6e-1, mu: [0, 1e-2]}\ngenerate: {seeds: [1, 2], N: 64}\n"
      "relax: {t_relax_min: 1e1}\npreset: t\nintegrator: {dt: 5e-2}\n",
      "b.yaml", {}, products::pipeline_schema());
  const std::vector<std::string> keys = {"generate.N", "relax.t_relax_min", "compress.mu",
                                         "integrator.dt", "compress.phi_max"};
  EXPECT_EQ(store::canonical_params(a.resolved(keys)), store::canonical_params(b.resolved(keys)));
  const Params c =
      Params::parse(kBase, "c.yaml", {"compress.phi_max=0.861"}, products::pipeline_schema());
  EXPECT_NE(store::canonical_params(a.resolved(keys)), store::canonical_params(c.resolved(keys)));
}

TEST(Params, NanAndInfinityAreNotNumbers) {
  // Every numeric kind, from the file and from --set, in every spelling YAML or C knows.
  for (const char* bad : {"nan", "NaN", ".nan", "inf", "-inf", ".inf", "-.Inf", "1e400"}) {
    const std::string v = bad;
    EXPECT_NE(error_of(kBase, {"integrator.dt=" + v}).find("integrator.dt = " + v + " is not a number"),
              std::string::npos) << v;
    EXPECT_NE(error_of(kBase, {"relax.max_steps=" + v}).find("is not an integer"), std::string::npos) << v;
    EXPECT_NE(error_of(kBase, {"compress.mu=[0.01, " + v + "]"}).find("is not a list of numbers"),
              std::string::npos) << v;
    std::string text = kBase;
    text.replace(text.find("phi_max: 0.86"), 13, "phi_max: " + v);
    EXPECT_NE(error_of(text).find("test.yaml:9: compress.phi_max = " + v + " is not a number"),
              std::string::npos) << v;
  }
}

TEST(Params, AStrainAmplitudeIsBetween1e12AndOne) {
  for (const char* key : {"find_phic.gamma0", "fit.gamma0_min", "figures.fig2.gamma0"})
    for (const char* bad : {"1e300", "4.9e-324", "1e-13", "0"})
      EXPECT_NE(error_of(kBase, {std::string(key) + "=" + bad})
                    .find("is out of range: allowed [1e-12, 1]"),
                std::string::npos) << key << " = " << bad;
  EXPECT_NE(error_of(kBase, {"figures.fig1.gamma0=[1e-6, 2]"}).find("has 2 out of range: allowed [1e-12, 1]"),
            std::string::npos);
  EXPECT_EQ(error_of(kBase, {"find_phic.gamma0=1"}), "");
  EXPECT_EQ(error_of(kBase, {"find_phic.gamma0=1e-12"}), "");
}

TEST(Params, AShearFrequencyIsBetween1e8And10) {
  for (const char* bad : {"1e-300", "1e-9", "11", "0"}) {
    EXPECT_NE(error_of(kBase, {std::string("shear.omega=") + bad})
                  .find("is out of range: allowed [1e-08, 10]"),
              std::string::npos) << bad;
    EXPECT_NE(error_of(kBase, {std::string("figures.S1.omega=[1e-3, ") + bad + "]"})
                  .find("out of range: allowed [1e-08, 10]"),
              std::string::npos) << bad;
  }
  EXPECT_EQ(error_of(kBase, {"shear.omega=1e-8"}), "");
  EXPECT_EQ(error_of(kBase, {"shear.omega=10"}), "");
}

TEST(Params, APresetNameIsAPlainIdentifierAndNotTheStore) {
  // It names <root>/<preset>/: "store" or "." would put dag.mk into the store or the root.
  for (const char* bad : {"store", ".", "..", "1x", "a.b", "-x"}) {
    std::string text = kBase;
    text.replace(0, std::string("preset: t").size(), std::string("preset: ") + bad);
    EXPECT_NE(error_of(text).find("is not a name: a letter, then letters, digits, '_' and '-'"),
              std::string::npos) << bad << ": " << error_of(text);
  }
  std::string ok = kBase;
  ok.replace(0, std::string("preset: t").size(), "preset: rest_n4000-b");
  EXPECT_EQ(error_of(ok), "");
}

TEST(Params, ASecondYamlDocumentIsRefusedNamingItsLine) {
  // yaml-cpp's Load reads the first document and drops the rest without a word.
  const std::string two = kBase + "---\ngenerate:\n  N: 128\n";
  EXPECT_NE(error_of(two).find("test.yaml:10: a second YAML document (after ---)"),
            std::string::npos) << error_of(two);
  EXPECT_NE(error_of(kBase + "---\n").find("a second YAML document"), std::string::npos);
  EXPECT_EQ(error_of("---\n" + kBase), "") << "one document, marked as such";
}

TEST(Params, AKeySetTwiceOnTheCommandLineIsRefused) {
  const std::string e = error_of(kBase, {"relax.T_th=1e-9", "relax.T_th=1e-7"});
  EXPECT_NE(e.find("--set relax.T_th=1e-7: 'relax.T_th' is already set by --set relax.T_th=1e-9"),
            std::string::npos) << e;
  EXPECT_NE(error_of(kBase, {"relax.T_th=1e-9", "relax.T_th=1e-9"}).find("already set"),
            std::string::npos) << "even to the same value: one place per key";
  EXPECT_EQ(error_of(kBase, {"relax.T_th=1e-9", "generate.N=128"}), "");
}

TEST(Params, ADuplicatedKeyIsRefusedNamingBothLines) {
  std::string text = kBase;
  text.replace(text.find("  N: 64\n"), 8, "  N: 64\n  N: 128\n");
  EXPECT_NE(error_of(text).find("test.yaml:6: duplicate key 'generate.N' (first at test.yaml:5)"),
            std::string::npos) << error_of(text);
  // The same key spelled dotted and nested, and a whole section given twice.
  EXPECT_NE(error_of(kBase + "generate.N: 128\n").find("test.yaml:10: duplicate key 'generate.N' (first at test.yaml:5)"),
            std::string::npos) << error_of(kBase + "generate.N: 128\n");
  EXPECT_NE(error_of(kBase + "relax:\n  T_th: 1.0e-9\n").find("test.yaml:10: duplicate key 'relax' (first at test.yaml:2)"),
            std::string::npos);
}

TEST(Params, AQuotedNumberIsAStringNotANumber) {
  std::string n_quoted = kBase;
  n_quoted.replace(n_quoted.find("N: 64"), 5, "N: \"64\"");
  EXPECT_NE(error_of(n_quoted).find("test.yaml:5: generate.N = \"64\" is a quoted string, not an integer"),
            std::string::npos) << error_of(n_quoted);
  EXPECT_NE(error_of(kBase + "integrator:\n  dt: '0.05'\n")
                .find("test.yaml:11: integrator.dt = \"0.05\" is a quoted string, not a number"),
            std::string::npos) << error_of(kBase + "integrator:\n  dt: '0.05'\n");
  std::string item_quoted = kBase;
  item_quoted.replace(item_quoted.find("mu: [0.0, 0.01]"), 15, "mu: [0.0, \"0.01\"]");
  EXPECT_NE(error_of(item_quoted).find("test.yaml:8: compress.mu = [0.0, 0.01] has \"0.01\", a quoted string"),
            std::string::npos) << error_of(item_quoted);
  EXPECT_EQ(error_of(item_quoted).find("missing required key"), std::string::npos)
      << "a key given with a bad value is not also missing";
  EXPECT_NE(error_of(kBase, {"generate.N=\"128\""}).find("is a quoted string, not an integer"),
            std::string::npos);
  // A quoted choice or name is still one; a plain number still a number.
  EXPECT_EQ(error_of(kBase + "model:\n  tangential_rule: \"rescale\"\n"), "");
  EXPECT_EQ(error_of(kBase, {"generate.N=128"}), "");
}

std::string load_error_of(const std::filesystem::path& file) {
  try {
    Params::load(file, {}, products::pipeline_schema());
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, AParamsFileMustBeASmallRegularFile) {
  const test_support::TempDir dir;
  const std::filesystem::path big = dir / "big.yaml";
  {
    std::ofstream out(big);
    out << kBase;
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int k = 0; k < 1100; ++k) out << comment;  // valid YAML, just over 1 MiB
  }
  ASSERT_GT(std::filesystem::file_size(big), Params::kMaxFileBytes);
  EXPECT_NE(load_error_of(big).find("big.yaml: the params file is larger than 1 MiB"), std::string::npos)
      << load_error_of(big);
  std::filesystem::resize_file(big, Params::kMaxFileBytes);  // at the cap: read, and parsed
  EXPECT_EQ(load_error_of(big), "");

  // Endless or blocking: refused by what they are, before a byte is read.
  EXPECT_NE(load_error_of("/dev/zero").find("/dev/zero: the params file is not a regular file"),
            std::string::npos);
  const std::filesystem::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(load_error_of(fifo).find("is not a regular file"), std::string::npos);
  EXPECT_NE(load_error_of(dir.path()).find("is not a regular file"), std::string::npos);
}

TEST(Params, EveryPresetLoadsAndNamesItself) {
  // Every file of params/, not a list that a new preset can be left out of.
  std::vector<std::string> loaded;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(FJ_SOURCE_DIR) + "/params")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    const Params p = Params::load(entry.path(), {}, products::pipeline_schema());
    EXPECT_EQ(p.text("preset"), name) << entry.path();
    loaded.push_back(name);
  }
  for (const char* preset : {"smoke", "quick", "n4000", "paper"})
    EXPECT_NE(std::find(loaded.begin(), loaded.end(), preset), loaded.end()) << preset;
}

}  // namespace
}  // namespace fj::params
