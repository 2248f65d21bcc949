#include "pipeline/cli/StageKeys.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/cli/CompressSettings.h"
#include "pipeline/cli/ContactLawParams.h"
#include "pipeline/cli/FindPhicSettings.h"
#include "pipeline/cli/GenerateSettings.h"
#include "pipeline/cli/LinearSettings.h"
#include "pipeline/cli/RelaxSettings.h"
#include "pipeline/cli/ScalingFitSettings.h"
#include "pipeline/cli/ShearSettings.h"
#include "store/CanonicalParams.h"

namespace fj::pipeline {

namespace {

std::vector<std::string> sorted_unique(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

std::string RunKey::key() const { return store::compute_key(stage, version, params, inputs); }

RunKey generate_key(const params::Params& p, std::int64_t seed) {
  YAML::Node key = p.resolved(generate_param_keys(p));
  key["generate"]["seed"] = std::to_string(seed);
  return {"generate", 1, key, {}};
}

std::string rule_label(bool rest, double force_tol, double p_floor, bool fire) {
  if (!rest) return "cold";
  char text[64];
  std::snprintf(text, sizeof text, "%s %g/%g", fire ? "fire" : "rest", force_tol, p_floor);
  return text;
}

RunKey compress_key(const params::Params& p, double mu, const std::string& generate) {
  YAML::Node key = p.resolved(compress_param_keys(p));
  key["compress"]["mu"] = params::real_value(mu);
  return {"compress", 1, key, {generate}};
}

bool static_phi_c(const params::Params& p) { return p.text("find_phic.method") == "static"; }
bool static_g_lin(const params::Params& p) { return p.text("fit.g_lin_method") == "static"; }

namespace {
// Version 2: Eigen scalar (src/linear/CMakeLists.txt), so that the solves' bits no longer depend
// on the CPU's vector width; the numbers moved in the last digits. Version 3: each state records
// whether the rule of rest classed it unjammed (LinearArtifact.h), for the report and Fig S4.
constexpr int kLinearVersion = 3;
}  // namespace

RunKey linear_key(const params::Params& p, const std::string& compress) {
  return {"linear", kLinearVersion, p.resolved(linear_param_keys()), {compress}};
}

RunKey find_phic_key(const params::Params& p, const std::string& compress,
                     const std::string& linear, const std::string& compress_rule) {
  // Version 2 on a compression under the rule of rest: the states it classed unjammed are below
  // phi_c (pipeline/runs/JammingScan.h). A cold compression's scan did not change: version 1 still,
  // so its artifacts and the galleries made of them keep their keys.
  const int version = compress_rule == "rest" ? 2 : 1;
  if (static_phi_c(p)) {
    if (linear.empty())
      throw params::ParamError("find_phic.method = static needs the linear artifact of the "
                               "compression");
    return {"find_phic", version, p.resolved(find_phic_param_keys(p)), {compress, linear}};
  }
  return {"find_phic", version, p.resolved(find_phic_param_keys(p)), {compress}};
}

namespace {

// A shear's key: its params, where its state stands (one field of shear: its phi, its phi -
// phi_c, a saved state's index, or a bare state's mu), gamma0, and its inputs.
RunKey shear_key(const params::Params& p, const char* where, const YAML::Node& at, double gamma0,
                 std::vector<std::string> inputs) {
  YAML::Node key = p.resolved(shear_param_keys());
  key["shear"][where] = at;
  key["shear"]["gamma0"] = params::real_value(gamma0);
  return {"shear", 1, key, std::move(inputs)};
}

}  // namespace

RunKey shear_key_at_phi(const params::Params& p, const std::string& compress, double phi,
                        double gamma0) {
  return shear_key(p, "phi", params::real_value(phi), gamma0, {compress});
}
RunKey shear_key_at_dphi(const params::Params& p, const std::string& compress,
                         const std::string& find_phic, double dphi, double gamma0) {
  return shear_key(p, "dphi", params::real_value(dphi), gamma0, {compress, find_phic});
}
RunKey shear_key_of_saved_state(const params::Params& p, const std::string& compress,
                                std::size_t index, double gamma0) {
  return shear_key(p, "state", YAML::Node(std::to_string(index)), gamma0, {compress});
}
RunKey shear_key_of_state(const params::Params& p, const std::string& state, double mu,
                          double gamma0) {
  // The state's artifact records no law: mu joins the key (model.* is in shear_param_keys).
  return shear_key(p, "mu", params::real_value(mu), gamma0, {state});
}

RunKey linear_key_of_saved_state(const params::Params& p, const std::string& compress,
                                 std::size_t index) {
  YAML::Node key = p.resolved(linear_param_keys());
  key["linear"]["state"] = std::to_string(index);
  return {"linear", kLinearVersion, key, {compress}};
}

RunKey linear_key_of_state(const params::Params& p, const std::string& state, double mu) {
  // Unlike a compression, the state records no law: model.* and mu join the key.
  // integrator.dt: the force of a moving contact is the spring after this step (ContactLaw.h),
  // so the pressure measured of a state with velocities depends on it.
  std::vector<std::string> keys = linear_param_keys();
  keys.push_back("integrator.dt");
  for (const std::string& k : contact_law_keys()) keys.push_back(k);
  YAML::Node key = p.resolved(keys);
  key["linear"]["mu"] = params::real_value(mu);
  return {"linear", kLinearVersion, key, {state}};
}

namespace {

// Version 2: the fits' numbers changed with phi_c per sample (SamplePhiC) and the schema
// readers (2026-12-16) while their keys stayed; a store made before then held fits that a
// fresh run no longer gives (the quick gallery's did), and version 2 makes it refit.
constexpr int kScalingVersion = 2;
// Version 3: the G0 fit's start (its grid over a) is the project's one line fit, analysis/LineFit
// (GSL's weighted line), instead of a line fit of its own: the fitted numbers moved in their last
// bits (issue 23).
// Version 4: the line of G0 against Z0 - Z_iso has an intercept (G0 = c + s dZ), the one fit
// that Fig S6 draws and the report judges (issue 21: they were two fits).
constexpr int kG0Version = 4;

// A fit's key: `keys`, then fit.gamma0_min and fit.lin_points for the extrapolated G_lin, or
// fit.g_lin_method and `static_keys` for the static one, whose linear artifacts join the inputs.
RunKey fit_key(const params::Params& p, const std::string& stage, int version,
               std::vector<std::string> keys,
               const std::vector<std::string>& static_keys, std::vector<std::string> shears,
               std::vector<std::string> find_phic, std::vector<std::string> linear) {
  const bool by_static = static_g_lin(p);
  if (by_static != !linear.empty())
    throw params::ParamError(by_static ? "fit.g_lin_method = static needs linear artifacts"
                                       : "linear artifacts are only read with "
                                         "fit.g_lin_method = static");
  std::vector<std::string> method = {"fit.gamma0_min", "fit.lin_points"};
  if (by_static) {
    method = {"fit.g_lin_method"};
    method.insert(method.end(), static_keys.begin(), static_keys.end());
  }
  keys.insert(keys.begin(), method.begin(), method.end());
  return {stage, version, p.resolved(keys),
          concat(concat(sorted_unique(std::move(shears)), sorted_unique(std::move(find_phic))),
                 sorted_unique(std::move(linear)))};
}

}  // namespace

RunKey fit_scaling_key(const params::Params& p, std::vector<std::string> shears,
                       std::vector<std::string> find_phic, std::vector<std::string> linear) {
  return fit_key(p, "fit_scaling", kScalingVersion, scaling_fit_param_keys(), {},
                 std::move(shears), std::move(find_phic), std::move(linear));
}

RunKey fit_g0_dz_key(const params::Params& p, std::vector<std::string> shears,
                     std::vector<std::string> find_phic, std::vector<std::string> linear) {
  return fit_key(p, "fit_g0_dz", kG0Version, {}, {kG0StaticDphiKey}, std::move(shears),
                 std::move(find_phic), std::move(linear));
}

std::vector<std::string> unkeyed_reads(const params::Params& p, const YAML::Node& key_params) {
  const auto keyed = [&](const std::string& dotted) {
    YAML::Node node = YAML::Clone(key_params);
    for (std::size_t start = 0;;) {
      const std::size_t dot = dotted.find('.', start);
      const std::string part = dotted.substr(start, dot - start);
      if (!node.IsMap() || !node[part]) return false;
      node = node[part];
      if (dot == std::string::npos) return true;
      start = dot + 1;
    }
  };
  // A choice at the value the keys were made under before the choice existed: the key says it
  // by leaving the choice out (and holds that method's own params).
  static const std::pair<const char*, const char*> kFirstChoices[] = {
      {"relax.rule", "cold"}, {"relax.method", "dynamics"}, {"find_phic.method", "dynamic"}, {"fit.g_lin_method", "extrapolated"}};
  const auto first_choice = [&](const std::string& k) {
    for (const auto& [key, value] : kFirstChoices)
      if (k == key) return p.text(k) == value;  // k was read already
    return false;
  };
  std::vector<std::string> out;
  for (const std::string& k : p.reads()) {
    if (k == "integrator.skin" || k == "relax.max_steps" || first_choice(k)) continue;
    if (!keyed(k)) out.push_back(k);
  }
  return out;
}

}  // namespace fj::pipeline
