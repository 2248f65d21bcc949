// The artifact schemas of src/pipeline (docs/store.md, "Layouts"): each writer puts exactly the
// documented paths, columns and scalar order (what the content hashes of existing artifacts
// depend on), and its reader gives back what was written.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/cli/StageKeys.h"
#include "store/Table.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "pipeline/cli/InputError.h"
#include "store/Artifact.h"
#include "store/CanonicalParams.h"

namespace fj::pipeline {
namespace {

dem::SystemState two_disks() {
  dem::SystemState s;
  s.particles.add(-1.0, 0.0, 1.0);
  s.particles.add(1.0, 0.5, 1.0 / 1.4);
  s.box.L = 10.0;
  return s;
}

store::Artifact artifact(const std::string& stage, store::Content content,
                         const std::string& params, std::vector<std::string> inputs) {
  store::Artifact a;
  a.file = stage + ".h5";
  a.provenance.stage = stage;
  a.provenance.key = "key-of-" + stage;
  a.provenance.parameters = params;
  a.provenance.input_keys = std::move(inputs);
  a.content = std::move(content);
  return a;
}

std::vector<std::string> strings(const store::Content& c, const std::string& path,
                                 const std::string& name) {
  const auto* a = c.attribute(path, name);
  if (!a || !std::holds_alternative<std::vector<std::string>>(*a)) return {};
  return std::get<std::vector<std::string>>(*a);
}

TEST(CompressArtifact, AnIndexWrittenBeforeTheRestTestReadsAsNotMeasured) {
  store::Content c;
  put_compress_state(c, 0, two_disks());
  store::Table old({"phi", "z", "z_raw", "pressure"});
  old.add_row({0.80, 3.1, 3.3, 1e-4});
  store::put_table(c, "states/index", old,
                   {{"phi", "1"}, {"z", "1"}, {"z_raw", "1"}, {"pressure", "k_n"}});
  const store::Artifact a = artifact(
      "compress", c, "compress:\n  mu: 1e-02\nrelax:\n  t_relax_min: 2e+01\n", {"generate-key"});
  const CompressInput in = compress_input(a);
  ASSERT_EQ(in.index.size(), 1u);
  EXPECT_EQ(in.index[0].pressure, 1e-4);
  EXPECT_TRUE(std::isnan(in.index[0].rest_class));
  EXPECT_TRUE(std::isnan(in.index[0].relax_time));
}

TEST(CompressArtifact, StatesUnderTheirPrefixAndTheIndexTable) {
  store::Content c;
  put_compress_state(c, 0, two_disks());
  put_compress_state(c, 1, two_disks());
  CompressRow balanced{0.81, 3.5, 3.6, 2e-4};
  balanced.rest_class = 1;
  balanced.force_ratio = 5e-4;
  balanced.temperature = 1e-12;
  balanced.static_pressure = 1.9e-4;
  balanced.pressure_change = 3e-5;
  balanced.relax_time = 250;
  balanced.windows = 1;
  put_compress_index(c, {{0.80, 3.1, 3.3, 1e-4}, balanced});
  EXPECT_TRUE(c.has("states/0/particles/all/position"));
  EXPECT_TRUE(c.has("states/1/connectivity/contacts/delta"));
  EXPECT_EQ(strings(c, "states/index", "columns"),
            (std::vector<std::string>{"phi", "z", "z_raw", "pressure", "rest_class", "force_ratio",
                                      "T", "static_pressure", "pressure_change", "relax_time",
                                      "windows"}));
  EXPECT_EQ(c.get<double>("states/index/z_raw"), (std::vector<double>{3.3, 3.6}));
  EXPECT_EQ(compress_state_prefix(7), "states/7/");

  const store::Artifact a =
      artifact("compress", c,
               "compress:\n  mu: 1e-02\nmodel:\n  kn: 2e+00\n  kt: 1e+00\n  eta_n: 5e-01\n"
               "  eta_t: 1e+00\n  tangential_rule: rescale\nrelax:\n  t_relax_min: 2e+01\n",
               {"generate-key"});
  const CompressInput in = compress_input(a);
  EXPECT_EQ(in.mu, 0.01);
  EXPECT_EQ(in.t_relax_min, 20.0);
  EXPECT_EQ(in.generate, "generate-key");
  ASSERT_EQ(in.index.size(), 2u);
  EXPECT_EQ(in.index[1].pressure, 2e-4);
  EXPECT_EQ(in.index[1].rest_class, 1.0);
  EXPECT_EQ(in.index[1].force_ratio, 5e-4);
  EXPECT_EQ(in.index[1].pressure_change, 3e-5);
  EXPECT_EQ(in.index[1].windows, 1.0);
  EXPECT_TRUE(std::isnan(in.index[0].force_ratio)) << "not measured: NaN";
  EXPECT_EQ(in.rule_label(), "cold") << "no relax.rule recorded: the cold rule";
  // The rule's label by method, the one text plan's jobs and the report show (rule_label).
  CompressInput rest = in;
  rest.relax_rule = "rest", rest.force_tol = 1e-3, rest.p_floor = 1e-8;
  EXPECT_EQ(rest.rule_label(), "rest 0.001/1e-08");
  rest.relax_method = "fire";
  EXPECT_EQ(rest.rule_label(), "fire 0.001/1e-08");
  EXPECT_EQ(rest.rule_label(), rule_label(true, 1e-3, 1e-8, true));
  EXPECT_EQ(in.phis(), (std::vector<double>{0.80, 0.81}));
  EXPECT_EQ(in.nearest(0.8096), 1u);
  EXPECT_EQ(compress_state(a, 1).particles.y[1], 0.5);
  const dem::ContactLaw law = contact_law_of(a);
  EXPECT_EQ(law.kn, 2.0);
  EXPECT_EQ(law.eta_n, 0.5);
  EXPECT_EQ(law.mu, 0.01);
  EXPECT_EQ(law.rule, dem::TangentialRule::kRescale);

  EXPECT_THROW(compress_input(artifact("shear", c, "{}", {"x"})), InputError);
  EXPECT_THROW(contact_law_of(artifact("compress", c, "compress:\n  mu: 1e-02\n", {})),
               InputError);
}

TEST(GenerateArtifact, TheStateAtTheRoot) {
  store::Content c;
  put_generated(c, two_disks());
  EXPECT_TRUE(c.has("particles/all/position"));
  EXPECT_TRUE(c.has("observables/phi"));
  const store::Artifact a = artifact("generate", c, "generate:\n  N: 64\n", {});
  EXPECT_EQ(generated_state(a).particles.x[0], -1.0);
  EXPECT_EQ(generated_n(a), 64.0);
  EXPECT_THROW(generated_state(artifact("compress", c, "{}", {})), InputError);
}

TEST(ShearArtifact, TablesModuliAndFinalState) {
  protocol::ShearRecord r;
  r.time = {0.0, 1.0, 2.0};
  r.strain = {0.0, 1e-6, 2e-6};
  r.shear_stress = {0.0, 1e-7, 2e-7};
  r.pressure = {1e-3, 1e-3, 1e-3};
  r.sliding_fraction = {0.0, 0.1, 0.2};
  r.z = {3.5};
  r.z_raw = {3.7};
  r.final_state = two_disks();
  std::vector<analysis::CycleModuli> cycles(2);
  cycles[0].cycle = 0;
  cycles[0].storage = 0.2;
  cycles[0].loss = 0.01;
  cycles[1].cycle = 1;
  cycles[1].storage = 0.25;
  cycles[1].loss = 0.02;
  analysis::StressStrainLoop loop;
  loop.gamma = {0.0, 1e-6};
  loop.dsigma = {0.0, 2.5e-7};
  store::Content c;
  put_shear(c, r, cycles, loop, 0.01, 0.86, 1e-6);
  EXPECT_EQ(strings(c, "observables/shear", "columns"),
            (std::vector<std::string>{"time", "strain", "shear_stress", "pressure",
                                      "sliding_fraction"}));
  EXPECT_EQ(strings(c, "observables/cycles", "columns"),
            (std::vector<std::string>{"cycle", "G", "G_loss", "Z", "Z_raw"}));
  EXPECT_TRUE(std::isnan(c.get<double>("observables/cycles/Z")[1])) << "past the recorded Z";
  EXPECT_EQ(strings(c, "observables/loop", "columns"),
            (std::vector<std::string>{"strain", "stress_change"}));
  EXPECT_EQ(strings(c, "results/moduli", "names"),
            (std::vector<std::string>{"G", "G_loss", "mu", "phi", "gamma0"}));
  EXPECT_EQ(c.get_scalar_double("results/moduli/G/value"), 0.25) << "the last cycle's";
  EXPECT_EQ(c.get_scalar_double("results/moduli/G/error"), 0.0);
  EXPECT_TRUE(c.has("final/particles/all/position"));

  const store::Artifact a =
      artifact("shear", c, "shear:\n  omega: 1e-02\n", {"compress-key", "phic-key"});
  const ShearInput in = shear_input(a);
  EXPECT_EQ(in.sample, "compress-key");
  EXPECT_EQ(in.g, 0.25);
  EXPECT_EQ(in.g_loss, 0.02);
  EXPECT_EQ(in.mu, 0.01);
  EXPECT_EQ(in.phi, 0.86);
  EXPECT_EQ(in.gamma0, 1e-6);
  EXPECT_EQ(in.omega, 0.01);
  EXPECT_EQ(shear_loop(a).stress_change, loop.dsigma);
  EXPECT_EQ(shear_cycle_g(a), (std::vector<double>{0.2, 0.25}));
  EXPECT_TRUE(std::isnan(shear_input(artifact("shear", c, "{}", {"c"})).omega));
  EXPECT_THROW(shear_input(artifact("shear", c, "{}", {})), InputError) << "no compress input";

  store::Content none;
  EXPECT_THROW(put_shear(none, r, {}, loop, 0.01, 0.86, 1e-6), std::runtime_error);
}

PhicResult a_scan(bool by_static) {
  PhicResult r;
  r.phi_c = 0.842;
  r.phi_c_error = 0.002 / std::sqrt(12.0);
  r.z0 = 3.6;
  r.z0_raw = 3.9;
  r.pressure = 1e-4;
  r.mu = 0.01;
  r.gamma0 = by_static ? 0.0 : 1e-4;
  r.g_th = 1e-3;
  r.index = 5;
  r.grid_size = 9;
  r.shears = by_static ? 0 : 2;
  r.found = r.step_confirmed = true;
  r.by_static = by_static;
  r.message = "jammed at 0.842";
  r.trials = {{3, 0.838, 1e-5, 1e-7, by_static ? PhicPhase::kStatic : PhicPhase::kCoarse, 3.1, 3.2},
              {5, 0.842, 2e-3, 1e-6, by_static ? PhicPhase::kStatic : PhicPhase::kFine, 3.6, 3.9}};
  return r;
}

TEST(PhicArtifact, ScalarsInTheirOrderTrialsAndRoundTrip) {
  for (bool by_static : {false, true}) {
    store::Content c;
    put_phic(c, a_scan(by_static));
    std::vector<std::string> names = {"phi_c", "Z0", "Z0_raw", "pressure", "mu",
                                      "gamma0", "index", "found", "at_grid_start",
                                      "step_confirmed", "grid_size", "shears"};
    if (by_static) names.push_back("static");
    EXPECT_EQ(strings(c, "fit/scalars", "names"), names);
    EXPECT_EQ(c.get_scalar_double("fit/scalars/phi_c/error"), 0.002 / std::sqrt(12.0));
    EXPECT_EQ(c.get_scalar_double("fit/scalars/Z0/error"), 0.0);
    EXPECT_TRUE(std::isnan(c.get_scalar_double("fit/scalars/found/error")));
    EXPECT_EQ(strings(c, "trials", "columns"),
              (std::vector<std::string>{"index", "phi", "G", "G_loss", "phase", "z", "z_raw"}));
    EXPECT_EQ(strings(c, "trials", "phase_codes").size(), by_static ? 1u : 3u);
    EXPECT_EQ(c.get<double>("trials/phase")[1], by_static ? 3.0 : 1.0);

    const store::Artifact a =
        artifact("find_phic", c, "{find_phic: {G_th: 1e-03}}", {"compress-key"});
    const PhicInput in = phic_input(a);
    EXPECT_EQ(in.g_th, 1e-3) << "G_th is the key's";
    EXPECT_TRUE(std::isnan(phic_input(artifact("find_phic", c, "{}", {"compress-key"})).g_th))
        << "layout 2 stores no G_th of its own: not recorded, not measured";
    EXPECT_EQ(in.sample, "compress-key");
    EXPECT_EQ(in.phi_c, 0.842);
    EXPECT_EQ(in.phi_c_error, 0.002 / std::sqrt(12.0));
    EXPECT_EQ(in.z0_raw, 3.9);
    EXPECT_EQ(in.method, "dynamic") << "not recorded";
    EXPECT_TRUE(std::isnan(in.method_gamma0)) << "not recorded";
    const PhicInput recorded = phic_input(artifact(
        "find_phic", c, "{find_phic: {method: static, gamma0: 1e-07, G_th: 1e-03}}",
        {"compress-key"}));
    EXPECT_EQ(recorded.method, "static");
    EXPECT_EQ(recorded.method_gamma0, 1e-7);
    const PhicResult back = phic_result(a);
    EXPECT_EQ(back.by_static, by_static);
    EXPECT_EQ(back.phi_c_error, 0.002 / std::sqrt(12.0));
    EXPECT_EQ(back.index, 5u);
    EXPECT_EQ(back.shears, by_static ? 0u : 2u);
    EXPECT_TRUE(back.step_confirmed);
    EXPECT_FALSE(back.at_grid_start);
    EXPECT_EQ(back.message, "jammed at 0.842");
    ASSERT_EQ(back.trials.size(), 2u);
    EXPECT_EQ(back.trials[1].phase, by_static ? PhicPhase::kStatic : PhicPhase::kFine);
    EXPECT_EQ(back.trials[0].g_loss, 1e-7);
  }
}

// Two samples, one state each with a G_lin, for the fit artifacts.
struct FitFixture {
  FitInputs inputs;
  std::vector<Sweep> sweeps;
  FitFixture() {
    inputs.samples = {"a", "b"};
    for (const char* s : {"b", "a"}) {
      Sweep w;
      w.sample = s;
      w.mu = 0.01;
      w.phi = 0.85;
      w.has_phi_c = true;
      w.phi_c = 0.84;
      w.phi_c_own = true;
      w.phi_c_samples = 1;
      w.has_g_lin = true;
      w.g_lin.g_lin = 0.3;
      w.g_lin.uncertainty = 0.01;
      w.g_lin.used = {0, 1, 2};
      w.shears = {0, 1, 2};
      sweeps.push_back(w);
    }
  }
};

TEST(ScalingArtifact, FitPointsAndGLinRoundTrip) {
  const FitFixture f;
  analysis::ScalingFitResult fit;
  fit.params = {1.0, 0.9, -1.1, 1.2};
  fit.std_errors = {0.1, 0.2, 0.3, 0.4};
  fit.covariance = std::vector<double>(16, 0.5);
  fit.dof = 3;
  fit.converged = true;
  fit.used = {0};
  fit.message = "ok";
  std::vector<ScalingRow> rows(2);
  rows[0].x = 2.0;
  rows[0].used = 1.0;
  rows[1].reason = ScalingReason::kSecondPlateau;
  store::Content c;
  put_scaling(c, fit, {0.01, 0.02, 0.03, 0.04}, 1, rows, f.inputs, f.sweeps);
  EXPECT_EQ(strings(c, "fit/scaling", "names"),
            (std::vector<std::string>{"b1", "b2", "A0", "A1", "c", "b1_phi_c", "b2_phi_c",
                                      "A0_phi_c", "A1_phi_c", "chi2", "dof",
                                      "reduced_chi2", "iterations", "converged", "points", "used",
                                      "second_plateau", "phi_c_averaged_mu"}));
  EXPECT_EQ(c.at("fit/covariance").shape, (std::vector<std::uint64_t>{4, 4}));
  EXPECT_EQ(strings(c, "points", "columns"),
            (std::vector<std::string>{"sample", "mu", "phi", "phi_c", "dphi", "gamma0", "G",
                                      "G_lin", "x", "G_over_G_lin", "F", "G_frictionless", "used",
                                      "reason"}));
  EXPECT_EQ(strings(c, "points", "reason_codes").size(), 5u);
  EXPECT_EQ(strings(c, "points", "samples"), f.inputs.samples);
  EXPECT_EQ(strings(c, "g_lin", "columns").back(), "static") << "no used column in fit_scaling";

  const store::Artifact a = artifact("fit_scaling", c, "{}", {});
  const ScalingOutput s = scaling_output(a);
  EXPECT_EQ(s.a1.value, 1.2);
  EXPECT_EQ(s.c.error, 0.4);
  EXPECT_EQ(s.phi_c_errors.b2, 0.02);
  EXPECT_EQ(s.phi_c_errors.a1, 0.04);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.points, 2.0);
  EXPECT_EQ(s.used, 1.0);
  EXPECT_EQ(s.phi_c_averaged_mu, 1.0);
  EXPECT_EQ(s.message, "ok");
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].x, 2.0);
  EXPECT_EQ(s.rows[1].reason, ScalingReason::kSecondPlateau);
  EXPECT_EQ(s.samples, f.inputs.samples) << "the keys the points' `sample` indexes";
  const GLinTable g = g_lin_table_of(a);
  ASSERT_EQ(g.rows.size(), 2u);
  EXPECT_EQ(g.rows[0].sample, 1.0) << "b is the second of the sorted samples";
  EXPECT_EQ(g.rows[0].n_used, 3.0);
  EXPECT_TRUE(std::isnan(g.rows[0].used));
  EXPECT_EQ(g.samples, f.inputs.samples);
  EXPECT_THROW(scaling_output(artifact("fit_g0_dz", c, "{}", {})), InputError);
}

TEST(G0Artifact, PerMuLineAndGLinWithUsed) {
  const FitFixture f;
  G0MuRow row;
  row.mu = 0.01;
  row.g0 = 0.05;
  row.a = 0.5;
  row.converged = 1.0;
  row.z0_error = 0.01;
  row.g0_error_phi_c = 0.003;
  row.weighted = 1.0;
  analysis::LineFit line;
  line.slope = 0.2;
  line.slope_error = 0.02;
  line.intercept = 0.004;
  line.intercept_error = 0.003;
  line.r_squared = 0.9;
  line.n = 3;
  line.dof = 1;
  store::Content c;
  put_g0(c, {row}, line, f.inputs, f.sweeps, {1.0, 0.0});
  EXPECT_EQ(strings(c, "per_mu", "columns"),
            (std::vector<std::string>{"mu", "states", "samples", "phi_c", "Z0", "Z0_raw",
                                      "Z_iso", "dZ", "G0", "G0_error", "A", "A_error", "a",
                                      "a_error", "chi2", "dof", "converged", "in_line",
                                      "Z0_error", "G0_error_phi_c", "a_error_phi_c",
                                      "weighted"}));
  EXPECT_EQ(strings(c, "fit/line", "names"),
            (std::vector<std::string>{"slope", "intercept", "r_squared", "r_squared_centered", "rss",
                                      "n", "dof"}));
  EXPECT_EQ(strings(c, "g_lin", "columns").back(), "used");

  const store::Artifact a = artifact("fit_g0_dz", c, "{}", {});
  const G0Output g = g0_output(a);
  ASSERT_EQ(g.per_mu.size(), 1u);
  EXPECT_EQ(g.per_mu[0].g0, 0.05);
  EXPECT_EQ(g.per_mu[0].a, 0.5);
  EXPECT_EQ(g.per_mu[0].z0_error, 0.01);
  EXPECT_EQ(g.per_mu[0].g0_error_phi_c, 0.003);
  EXPECT_EQ(g.per_mu[0].weighted, 1.0);
  EXPECT_EQ(g.g_lin_method, "extrapolated") << "not recorded";
  EXPECT_EQ(g.line.slope_error, 0.02);
  EXPECT_EQ(g.line.intercept, 0.004) << "the line S6 draws and the report judges has an intercept";
  EXPECT_EQ(g.line.intercept_error, 0.003);
  EXPECT_EQ(g.line.dof, 1u);
  EXPECT_EQ(g.line.n, 3u);
  const GLinTable t = g_lin_table_of(a);
  EXPECT_EQ(t.rows[0].used, 1.0);
  EXPECT_EQ(t.rows[1].used, 0.0);
}

TEST(RecordedParams, DottedKeysNumbersAndWhatFailed) {
  const store::Artifact a =
      artifact("compress", {}, "compress:\n  mu: 1e-02\n  tag: abc\nmodel: {kn: 1e+00}\n", {});
  EXPECT_EQ(recorded_real(a, "compress.mu"), 0.01);
  EXPECT_EQ(recorded_real(a, "model.kn"), 1.0);
  EXPECT_FALSE(recorded_real(a, "compress.phi").has_value());
  EXPECT_FALSE(recorded_real(a, "compress.mu.x").has_value());
  EXPECT_EQ(recorded_text(a, "compress.tag"), "abc");
  try {
    recorded_real(a, "compress.tag");
    FAIL() << "a text is not a number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compress.tag = 'abc' is not a number"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("compress.h5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(required_real(a, "relax.T_th"), InputError);
  EXPECT_THROW(recorded_real(a, "compress"), InputError) << "a map is not a scalar";
}

TEST(RecordedParams, WithoutSomeKeysAsCanonicalText) {
  const store::Artifact a = artifact(
      "shear", {},
      "shear:\n  omega: 1e-02\n  phi: 8.6e-01\n  gamma0: 1e-06\nmodel:\n  kn: 1e+00\n", {"c"});
  EXPECT_EQ(recorded_params_except(a, {"shear.phi", "shear.gamma0", "shear.dphi", "x.y"}),
            store::canonical_params(YAML::Load("{model: {kn: 1e+00}, shear: {omega: 1e-02}}")));
  EXPECT_EQ(recorded_params_except(a, {}), store::canonical_params(YAML::Load(
                                               a.provenance.parameters)));
  EXPECT_EQ(recorded_params_except(a, {"model"}),
            store::canonical_params(
                YAML::Load("{shear: {omega: 1e-02, phi: 8.6e-01, gamma0: 1e-06}}")));
}

}  // namespace
}  // namespace fj::pipeline
