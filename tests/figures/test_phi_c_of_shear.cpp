// S1 and S2 take phi - phi_c with pipeline::phi_c_of, the rule the fits use: a shear's own
// sample's find_phic, else the mean over the find_phic artifacts of its mu; none is bad input.
// On synthetic artifacts written through their schemas.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <variant>

#include "common/TempDir.h"
#include "figures/FigureInputs.h"
#include "params/Params.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "pipeline/cli/InputError.h"
#include "products/ManifestCheck.h"
#include "store/Sha256.h"
#include "store/StageRun.h"

namespace fj::figures {
namespace {

std::string sample(const std::string& name) { return store::Sha256::of("compress " + name); }

std::string write_shear(const std::filesystem::path& root, const std::string& s, double mu,
                        double phi) {
  YAML::Node p;
  p["shear"]["omega"] = params::real_value(1e-2);
  p["shear"]["phi"] = params::real_value(phi);
  p["shear"]["gamma0"] = params::real_value(1e-4);
  store::StageRun run(root, "shear", 1, p, {s});
  store::Content c;
  pipeline::put_shear_moduli(c, {0.1, 0.01, mu, phi, 1e-4});
  run.finish(c);
  return run.key();
}

std::string write_phic(const std::filesystem::path& root, const std::string& s, double mu,
                       double phi_c) {
  YAML::Node p;
  p["find_phic"]["G_th"] = params::real_value(1e-3);
  store::StageRun run(root, "find_phic", 1, p, {s});
  store::Content c;
  pipeline::PhicResult r;
  r.phi_c = phi_c;
  r.mu = mu;
  r.found = true;
  pipeline::put_phic(c, r);
  run.finish(c);
  return run.key();
}

double number(const Cell& c) { return std::get<double>(c); }

TEST(PhiCOfShear, S1TakesTheOwnPhiCElseTheMeanOfItsMu) {
  test_support::TempDir dir;
  const std::filesystem::path root = dir.root();
  pipeline::Manifest m;
  m.product = "S1";
  m.param("mu", 0.01);
  m.param("gamma0", 1e-4);
  m.add("shear", "shear", write_shear(root, sample("a"), 0.01, 0.850));
  m.add("shear", "shear", write_shear(root, sample("b"), 0.01, 0.853));  // no find_phic of b
  m.add("phic", "find_phic", write_phic(root, sample("a"), 0.01, 0.840));
  m.add("phic", "find_phic", write_phic(root, sample("c"), 0.01, 0.842));
  m.add("phic", "find_phic", write_phic(root, sample("d"), 0.1, 0.830));  // another mu

  const std::vector<DataTable> tables = products::figure_tables(FigureInputs(root, m, "S1.txt"));
  const DataTable& g = tables.at(0);
  ASSERT_EQ(g.columns().at(5), "phi_c");
  ASSERT_EQ(g.series().size(), 2u);  // phi - phi_c = 0.012 (b) and 0.010 (a), descending
  const Row& b = g.series()[0].rows.at(0);
  const Row& a = g.series()[1].rows.at(0);
  // The table's phi_c is phi - (phi - phi_c), as S1 computes it.
  EXPECT_EQ(number(a[5]), 0.850 - (0.850 - 0.840)) << "a's own phi_c";
  EXPECT_EQ(number(b[5]), 0.853 - (0.853 - (0.840 + 0.842) / 2.0)) << "the mean of a and c";
  EXPECT_NEAR(number(b[3]), 0.012, 1e-12);
  EXPECT_NEAR(number(a[3]), 0.010, 1e-12);

  // A shear at a mu no find_phic has: bad input, naming the shear.
  pipeline::Manifest none = m;
  const std::string lone = write_shear(root, sample("e"), 1.0, 0.83);
  none.add("shear", "shear", lone);
  try {
    products::figure_tables(FigureInputs(root, none, "S1.txt"));
    FAIL();
  } catch (const pipeline::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(lone), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fj::figures
