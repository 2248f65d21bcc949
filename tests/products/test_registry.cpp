// The product registry (src/products/): every figure has its script and its table builder, every
// group names a stage that exists, the report reads only groups it declares, and a manifest that
// holds a group, param or stage its product does not declare is refused, naming both.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <stdexcept>

#include "pipeline/cli/InputError.h"
#include "pipeline/files/Manifest.h"
#include "products/ManifestCheck.h"
#include "products/ManifestWriter.h"
#include "products/Registry.h"

namespace fj::products {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = FJ_SOURCE_DIR;
const std::string kKey(64, 'a');

// The message of the InputError that check_manifest throws, or "" when it accepts.
std::string refusal(const ProductSpec& spec, const pipeline::Manifest& m) {
  try {
    check_manifest(spec, m, "m.txt");
  } catch (const pipeline::InputError& e) {
    return e.what();
  }
  return "";
}

pipeline::Manifest manifest_of(const std::string& product) {
  pipeline::Manifest m;
  m.product = product;
  return m;
}

TEST(ProductRegistry, EveryFigureHasItsScriptAndATableBuilder) {
  std::set<std::string> names;
  std::size_t reports = 0;
  for (const ProductSpec* p : all_products()) {
    EXPECT_TRUE(names.insert(p->name).second) << "registered twice: " << p->name;
    EXPECT_TRUE(pipeline::is_plain_name(p->name)) << p->name;
    if (p->figure()) {
      EXPECT_NE(p->tables, nullptr) << p->name << " has no table builder";
      EXPECT_TRUE(fs::is_regular_file(kSource / "figures" / (p->name + ".gp")))
          << p->name << " has no figures/" << p->name << ".gp";
      EXPECT_FALSE(p->carries_figures) << p->name;
    } else {
      ++reports;
      EXPECT_EQ(p->tables, nullptr) << p->name;
    }
    EXPECT_EQ(find_product(p->name), p);
  }
  EXPECT_EQ(reports, 1u);
  EXPECT_EQ(find_product("fig9"), nullptr);
  EXPECT_THROW(product("fig9"), std::logic_error);
}

TEST(ProductRegistry, EveryGroupNamesAStageThatExists) {
  for (const ProductSpec* p : all_products()) {
    EXPECT_FALSE(p->groups.empty()) << p->name;
    std::set<std::string> groups;
    for (const GroupSpec& g : p->groups) {
      EXPECT_TRUE(groups.insert(g.name).second) << p->name << " declares " << g.name << " twice";
      EXPECT_TRUE(fs::is_regular_file(kSource / "stages" / (g.stage + ".cpp")))
          << p->name << "." << g.name << ": no stage " << g.stage;
      EXPECT_FALSE(g.description.empty()) << p->name << "." << g.name;
    }
  }
}

TEST(ProductRegistry, TheReportReadsOnlyGroupsItDeclares) {
  const ProductSpec& report = product("report");
  // Every group a product routes to a report section is one the report's manifest may hold,
  // and the route is found again under its name in the report's manifest.
  std::size_t feeds = 0;
  for (const ProductSpec* p : all_products())
    for (const SectionFeed& f : p->report_sections) {
      ++feeds;
      const std::string g = f.group.find("<n>") == std::string::npos
                                ? f.group
                                : f.group.substr(0, f.group.find("<n>")) + "500" +
                                      f.group.substr(f.group.find("<n>") + 3);
      const std::string carried = p->carries_figures ? g : p->name + "." + g;
      EXPECT_TRUE(declared_group(report, carried)) << carried;
      ASSERT_TRUE(report_feed(carried)) << carried;
      EXPECT_EQ(report_feed(carried)->section, f.section) << carried;
      EXPECT_EQ(report_feed(carried)->product, p->name) << carried;
      EXPECT_EQ(report_feed(carried)->group, g) << carried;
    }
  EXPECT_EQ(feeds, 13u);  // one per section: ProductSpec.h's ReportSection
  // By hand: the routes a reader of stages/report.cpp expects.
  EXPECT_EQ(report_feed("fig1.shear")->section, ReportSection::linear_regime_shears);
  EXPECT_EQ(report_feed("S1.shear")->section, ReportSection::omega_shears);
  EXPECT_EQ(report_feed("finite_size.N1000.g0")->section, ReportSection::finite_size_g0);
  EXPECT_EQ(report_feed("finite_size.N1000.g0")->group, "N1000.g0");
  EXPECT_EQ(report_feed("trelax.phic")->section, ReportSection::protocol_phic);
  EXPECT_EQ(report_feed("trelax.phic")->product, "report");
  // S2 holds S1's artifacts; S7 S5's; S6 and S8 Fig 5's: each is read once, from the first.
  for (const char* unread : {"S2.shear", "S7.phic", "S6.g0", "S8.g0", "S4.shear", "protocol.trelax.phic",
                             "protocol.phic", "fig1.phic", "finite_size.N.g0"})
    EXPECT_FALSE(report_feed(unread)) << unread;
  EXPECT_EQ(report_param("fig1.phi"), ReportParam::linear_regime_phi);
  EXPECT_EQ(report_param("S1.gamma0"), ReportParam::omega_gamma0);
  EXPECT_FALSE(report_param("S2.gamma0"));
  EXPECT_FALSE(report_param("fig2.phi"));
  // A figure's group under its name, with the figure's stage.
  EXPECT_EQ(declared_group(report, "fig4.scaling")->stage, "fit_scaling");
  EXPECT_EQ(declared_group(report, "finite_size.N1000.g0")->stage, "fit_g0_dz");
  EXPECT_EQ(declared_group(report, "trelax.phic")->stage, "find_phic");
  // The protocol figure's variants and compressions, as plan carries them.
  EXPECT_EQ(declared_group(report, "protocol.trelax.phic")->stage, "find_phic");
  EXPECT_EQ(declared_group(report, "protocol.compress")->stage, "compress");
  for (const char* other : {"fig1.phic", "fig9.shear", "report.trelax.phic", "finite_size.N.g0",
                            "finite_size.N500.shear", "shear", "static.phic"})
    EXPECT_FALSE(declared_group(report, other)) << other;
}

// The schema is the stages' keys and each product's own, none lost and none held twice: a preset
// key of a product is found in pipeline_schema(), under the product's own prefix, and the stages'
// keys hold no figure's key.
TEST(ProductRegistry, EachProductOwnsItsPresetKeysAndTheSchemaJoinsThemAll) {
  std::size_t product_keys = 0;
  for (const ProductSpec* p : all_products()) {
    for (const params::Rule& r : p->keys) {
      ++product_keys;
      EXPECT_NE(pipeline_schema().find(r.key), nullptr) << r.key;
      EXPECT_TRUE(r.key.rfind("figures." + p->name + ".", 0) == 0 || r.key.rfind(p->name + ".", 0) == 0)
          << p->name << " owns " << r.key;
    }
  }
  EXPECT_GT(product_keys, 30u);  // figures.fig1.phi ... report.t_relax_mu
  const std::vector<params::Rule> stage = params::stage_rules();
  EXPECT_EQ(pipeline_schema().rules().size(), stage.size() + product_keys);
  for (const params::Rule& r : stage) EXPECT_NE(r.key.rfind("figures.", 0), 0u) << r.key;
  EXPECT_NE(pipeline_schema().find("figures.fig1.phi"), nullptr);
  EXPECT_NE(pipeline_schema().find("report.t_relax_min"), nullptr);
  EXPECT_NE(pipeline_schema().find("compress.delta_phi"), nullptr);
}

TEST(ProductRegistry, AKeyOutsideTheProductsPrefixOrDeclaredTwiceIsRefused) {
  auto message = [](const std::vector<const ProductSpec*>& products) -> std::string {
    try {
      (void)schema_of(products);
    } catch (const std::logic_error& e) {
      return e.what();
    }
    return "";
  };
  ProductSpec stray = product("fig2");
  stray.keys = {{"figures.fig1.phi", params::Kind::kReal, {0, 1, false, false}, {}, "0.5", "stray"}};
  EXPECT_NE(message({&stray}).find("product fig2 declares the key figures.fig1.phi, outside its own "
                                   "figures.fig2.* and fig2.*"),
            std::string::npos)
      << message({&stray});
  ProductSpec twice = product("fig1");
  EXPECT_NE(message({&product("fig1"), &twice}).find("lists figures.fig1.gamma0 twice"),
            std::string::npos);  // the first of fig1's keys in the order of names
  ProductSpec stage_key = product("fig1");
  stage_key.name = "compress";
  stage_key.keys = {{"compress.mu", params::Kind::kReal, {0, 1, true, false}, {}, "0", "a stage's"}};
  EXPECT_NE(message({&stage_key}).find("lists compress.mu twice"), std::string::npos);
  EXPECT_EQ(message(all_products()), "");
}

// The rows' "how computed" name the group each section is read from, as the products declare it:
// each label is a group the report routes to that section.
TEST(ProductRegistry, EachSectionsSourceIsTheGroupThatFeedsIt) {
  const report::Sources s = report_sources();
  const std::vector<std::pair<std::string, ReportSection>> labels = {
      {s.linear_regime, ReportSection::linear_regime_shears}, {s.loops, ReportSection::loop_shears},
      {s.jump, ReportSection::jump_shears},        {s.omega, ReportSection::omega_shears},
      {s.jump_phic, ReportSection::jump_phic},     {s.mu_phic, ReportSection::mu_phic},
      {s.protocol_phic, ReportSection::protocol_phic}, {s.scaling, ReportSection::scaling},
      {s.g0, ReportSection::g0}};
  for (const auto& [label, section] : labels) {
    ASSERT_FALSE(label.empty());
    const auto feed = report_feed(label);
    ASSERT_TRUE(feed.has_value()) << label;
    EXPECT_EQ(feed->section, section) << label;
  }
  EXPECT_EQ(report_param(s.jump_mu), ReportParam::jump_mu) << s.jump_mu;
}

TEST(ProductRegistry, APatternStandsForDigitsAsTheFiniteSizeGroupsDo) {
  for (const char* g : {"N500.phic", "N4000.phic", "N1.phic", "N.phic", "Nx.phic", "N500.g0",
                        "N-5.phic", "N5000000000000.phic", "M500.phic", "N500.phicx"}) {
    const bool finite_size = pipeline::finite_size_of_group(g) &&
                             std::string(g).substr(std::string(g).find('.')) == ".phic";
    EXPECT_EQ(matches("N<n>.phic", g), finite_size) << g;
  }
  EXPECT_TRUE(matches("shear", "shear"));
  EXPECT_FALSE(matches("shear", "shears"));
}

TEST(ManifestCheck, AnUndeclaredGroupIsRefusedNamingTheProductAndTheGroup) {
  pipeline::Manifest m = manifest_of("fig1");
  m.param("phi", 0.86);
  m.add("shear", "shear", kKey);
  EXPECT_EQ(refusal(product("fig1"), m), "");
  m.add("phic", "find_phic", kKey);  // fig3's group, not fig1's
  const std::string e = refusal(product("fig1"), m);
  EXPECT_NE(e.find("product fig1"), std::string::npos) << e;
  EXPECT_NE(e.find("'phic'"), std::string::npos) << e;
  EXPECT_NE(e.find("m.txt"), std::string::npos) << e;
}

TEST(ManifestCheck, AGroupOfAnotherStageOrAnUndeclaredParamIsRefused) {
  pipeline::Manifest m = manifest_of("fig3");
  m.add("phic", "shear", kKey);
  const std::string e = refusal(product("fig3"), m);
  EXPECT_NE(e.find("group 'phic' holds find_phic artifacts, not shear"), std::string::npos) << e;
  pipeline::Manifest p = manifest_of("fig3");
  p.param("gamma0", 1e-4);  // fig3 carries mu only
  const std::string f = refusal(product("fig3"), p);
  EXPECT_NE(f.find("product fig3 declares no param 'gamma0'"), std::string::npos) << f;
  // The manifest of another product than asked for.
  EXPECT_NE(refusal(product("fig1"), manifest_of("fig2")).find("product fig2"), std::string::npos);
}

TEST(ManifestCheck, TheReportAcceptsEveryFiguresGroupsAndParamsUnderItsName) {
  pipeline::Manifest m = manifest_of("report");
  m.param("fig1.phi", 0.86);
  m.param("S8.mu", 0.1);
  m.add("fig1.shear", "shear", kKey);
  m.add("finite_size.N500.phic", "find_phic", kKey);
  m.add("static.linear", "linear", kKey);
  EXPECT_EQ(refusal(product("report"), m), "");
  pipeline::Manifest bad = m;
  bad.add("fig1.bogus", "shear", kKey);
  const std::string e = refusal(product("report"), bad);
  EXPECT_NE(e.find("product report declares no group 'fig1.bogus'"), std::string::npos) << e;
  pipeline::Manifest param = m;
  param.param("fig4.phi", 0.86);  // fig4 carries no param
  EXPECT_NE(refusal(product("report"), param).find("'fig4.phi'"), std::string::npos);
}

TEST(ManifestCheck, RenderFindsOnlyFigures) {
  EXPECT_EQ(tables_for(manifest_of("S2"), "m.txt"), product("S1").tables);
  for (const char* name : {"report", "fig9"}) {
    try {
      tables_for(manifest_of(name), "m.txt");
      FAIL() << name;
    } catch (const pipeline::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("unknown product '") + name),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ManifestWriter, WritesTheDeclaredStageAndRefusesWhatIsNotDeclared) {
  pipeline::Manifest m;
  ManifestWriter w(product("fig3"), m);
  w.param("mu", 0.01);
  w.add("phic", kKey);
  EXPECT_EQ(m.product, "fig3");
  ASSERT_EQ(m.inputs.size(), 1u);
  EXPECT_EQ(m.inputs[0].stage, "find_phic");
  try {
    w.add("scaling", kKey);
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("product fig3 declares no group 'scaling'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(w.param("phi", 0.86), std::logic_error);
  EXPECT_EQ(m.inputs.size(), 1u);
  EXPECT_EQ(m.params.size(), 1u);
}

}  // namespace
}  // namespace fj::products
