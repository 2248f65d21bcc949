// plan builds the registry's products (src/products/), no more and no fewer, and every manifest
// it writes is one its product declares, on every preset of params/ (finite_size included).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "dag/Plan.h"
#include "params/Params.h"
#include "products/ManifestCheck.h"
#include "products/Registry.h"

namespace fj::dag {
namespace {

namespace fs = std::filesystem;

Plan plan_of(const std::string& preset, std::vector<std::string> sets = {}) {
  PlanPaths paths;
  paths.params = fs::path(FJ_SOURCE_DIR) / "params" / (preset + ".yaml");
  paths.root = "results-not-written";
  paths.sets = std::move(sets);
  return make_plan(paths);
}

std::set<std::string> registered() {
  std::set<std::string> names;
  for (const products::ProductSpec* p : products::all_products()) names.insert(p->name);
  return names;
}

TEST(PlanProducts, ThePlanBuildsEveryRegisteredProduct) {
  // finite_size only when the preset asks for other N.
  const Plan plan = plan_of("smoke", {"find_phic.method=static", "fit.g_lin_method=static",
                                      "finite_size.N=[16]", "finite_size.mu=[0.01]"});
  std::set<std::string> built;
  for (const Product& p : plan.products) EXPECT_TRUE(built.insert(p.name).second) << p.name;
  EXPECT_EQ(built, registered());
  for (const Product& p : plan.products) {
    const products::ProductSpec& spec = products::product(p.name);
    EXPECT_EQ(spec.figure(), !p.script.empty()) << p.name;
    if (spec.figure()) {
      EXPECT_EQ(p.script.filename(), p.name + ".gp");
    }
  }
}

TEST(PlanProducts, EveryManifestOfEveryPresetIsWhatItsProductDeclares) {
  for (const auto& entry : fs::directory_iterator(fs::path(FJ_SOURCE_DIR) / "params")) {
    if (entry.path().extension() != ".yaml") continue;
    const Plan plan = plan_of(entry.path().stem().string());
    for (const Product& p : plan.products) {
      EXPECT_NO_THROW(products::check_manifest(products::product(p.name), p.manifest, p.name))
          << entry.path() << " " << p.name;
      EXPECT_FALSE(p.manifest.inputs.empty()) << entry.path() << " " << p.name;
    }
  }
}

const Product& product_named(const Plan& plan, const std::string& name) {
  for (const Product& p : plan.products)
    if (p.name == name) return p;
  throw std::logic_error("no product " + name);
}

TEST(PlanProducts, S3WithoutAFrictionlessLoopNeedsNoMuZero) {
  // figures.S3.frictionless_gamma0 = 0: no mu = 0 shear, and no mu = 0 compression asked for.
  const Plan with = plan_of("smoke");
  EXPECT_FALSE(product_named(with, "S3").manifest.keys("frictionless").empty());
  const Plan without = plan_of("smoke", {"figures.S3.frictionless_gamma0=0"});
  EXPECT_TRUE(product_named(without, "S3").manifest.keys("frictionless").empty());
  EXPECT_FALSE(product_named(without, "S3").manifest.keys("shear").empty());
}

TEST(PlanProducts, S4DrawsTheOneSampleOfAOneSeedPreset) {
  const auto samples = [](const Plan& plan) {
    return product_named(plan, "S4").manifest.keys("phic").size();
  };
  EXPECT_EQ(samples(plan_of("smoke")), 2u);
  EXPECT_EQ(samples(plan_of("smoke", {"generate.seeds=[1]"})), 1u);
}

// figures.fig3.dphi / S4.dphi: a state at phi_c + dphi is Fig 4's shear of the same dphi and
// gamma0, one key and one job, not a second shear of the same state by its absolute phi.
TEST(PlanProducts, Fig3AndS4AtPhiCPlusDphiShareFig4sShears) {
  const auto keys = [](const Plan& plan, const std::string& name) {
    const auto k = product_named(plan, name).manifest.keys("shear");
    return std::set<std::string>(k.begin(), k.end());
  };
  const std::vector<std::string> grid = {
      "figures.fig3.mu=0.01", "figures.fig3.gamma0=[1.0e-6]", "figures.S4.mu=0.01",
      "figures.S4.gamma0=1.0e-6", "figures.fig4.mu=[0.01]", "figures.fig4.gamma0=[1.0e-6]",
      "figures.fig4.dphi=[2.0e-3, 1.0e-2]"};
  const Plan without = plan_of("smoke", grid);
  auto sets = grid;
  sets.push_back("figures.fig3.dphi=[2.0e-3, 1.0e-2]");
  sets.push_back("figures.S4.dphi=[2.0e-3]");
  const Plan with = plan_of("smoke", sets);
  // Fig 4's shears are the inputs of its fit_scaling.
  const auto scaling = product_named(with, "fig4").manifest.keys("scaling");
  ASSERT_EQ(scaling.size(), 1u);
  const auto& fit_inputs = with.job(scaling.front()).inputs;
  const std::set<std::string> fig4(fit_inputs.begin(), fit_inputs.end());
  EXPECT_EQ(keys(with, "fig3").size(), keys(without, "fig3").size() + 2);
  std::size_t shared = 0;
  for (const auto& k : keys(with, "fig3")) shared += fig4.count(k);
  EXPECT_EQ(shared, 2u);
  shared = 0;
  for (const auto& k : keys(with, "S4")) shared += fig4.count(k);
  EXPECT_EQ(shared, 2u) << "S4's two samples at phi_c + 2e-3, both in Fig 4's fit";
  std::size_t shears = 0, shears_before = 0;
  for (const Job& j : with.jobs) shears += j.stage == "shear";
  for (const Job& j : without.jobs) shears_before += j.stage == "shear";
  EXPECT_EQ(shears, shears_before) << "no new shear: Fig 4 runs them already";
}

// figures.fig3.cycles: the shears at one of Fig 3's amplitudes run longer (their work grows with
// the count, their key changes); an amplitude whose count is shear.cycles keeps the key it
// shares with Fig S4, and a count list of the wrong length is refused by its key.
TEST(PlanProducts, Fig3sCyclesLengthenOnlyTheShearsOfItsAmplitude) {
  const std::vector<std::string> grid = {
      "shear.cycles=2", "figures.fig3.mu=0.01", "figures.fig3.gamma0=[1.0e-8, 1.0e-4]",
      "figures.fig3.phi=[0.84, 0.86]", "figures.S4.gamma0=1.0e-4", "figures.S4.phi=[0.84, 0.86]"};
  const auto shears_of = [](const Plan& plan) {
    std::map<std::string, const Job*> by_label;
    for (const auto& k : product_named(plan, "fig3").manifest.keys("shear")) {
      const Job& j = plan.job(k);
      by_label[j.label.substr(0, j.label.find(" cycles="))] = &j;
    }
    return by_label;
  };
  const Plan base = plan_of("smoke", grid);
  auto sets = grid;
  sets.push_back("figures.fig3.cycles=[12, 2]");
  const Plan longer = plan_of("smoke", sets);
  const auto before = shears_of(base), after = shears_of(longer);
  ASSERT_EQ(before.size(), 4u);
  ASSERT_EQ(after.size(), 4u);
  const auto s4 = product_named(longer, "S4").manifest.keys("shear");
  const std::set<std::string> s4_keys(s4.begin(), s4.end());
  for (const auto& [label, job] : after) {
    const Job& old = *before.at(label);
    if (label.find("gamma0=1e-08") != std::string::npos) {
      EXPECT_NE(job->key, old.key) << label;
      EXPECT_DOUBLE_EQ(job->particle_steps, 6.0 * old.particle_steps) << label;
      EXPECT_NE(job->label.find("cycles=12"), std::string::npos) << job->label;
      EXPECT_NE(std::find(job->sets.begin(), job->sets.end(), "shear.cycles=12"), job->sets.end());
    } else {
      EXPECT_EQ(job->key, old.key) << label;
      EXPECT_TRUE(job->sets.empty()) << label;
      EXPECT_EQ(s4_keys.count(job->key), 1u) << label << ": no longer Fig S4's shear";
    }
  }
  sets.back() = "figures.fig3.cycles=[12]";
  try {
    plan_of("smoke", sets);
    ADD_FAILURE() << "one count for two amplitudes was taken";
  } catch (const params::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("figures.fig3.cycles"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 counts for 2 amplitudes"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fj::dag
