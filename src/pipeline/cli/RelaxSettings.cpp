#include "pipeline/cli/RelaxSettings.h"

namespace fj::pipeline {

namespace {

void read_rest(const params::Params& p, dem::RelaxSettings& r) {
  r.mechanical_rest = true;
  r.criteria.force_tolerance = p.real("relax.force_tol");
  r.criteria.pressure_floor = p.real("relax.P_floor");
  r.check_interval = p.real("relax.t_check");
}

void read_fire(const params::Params& p, dem::RelaxSettings& r) {
  r.method = dem::RelaxMethod::kFire;
  r.fire.dt_max = p.real("relax.fire_dt_max");
}

}  // namespace

bool fire_method(const params::Params& p) { return p.text("relax.method") == "fire"; }

const std::vector<std::string>& rest_rule_keys() {  // read_rest, and the choice of the rule
  static const std::vector<std::string> keys = {"relax.rule", "relax.force_tol", "relax.P_floor",
                                                "relax.t_check"};
  return keys;
}

const std::vector<std::string>& fire_method_keys() {  // read_fire, and the choice of the method
  static const std::vector<std::string> keys = {"relax.method", "relax.fire_dt_max"};
  return keys;
}

dem::RelaxSettings compress_relax_settings(const params::Params& p) {
  dem::RelaxSettings r;
  r.criteria.temperature_threshold = p.real("relax.T_th");
  r.min_time = p.real("relax.t_relax_min");
  r.max_steps = static_cast<std::uint64_t>(p.integer("relax.max_steps"));
  // FIRE under the cold rule was refused where the params were loaded (params/PipelineRules.cpp).
  if (fire_method(p)) read_fire(p, r);
  if (p.text("relax.rule") == "rest") read_rest(p, r);
  return r;
}

dem::RelaxSettings generate_relax_settings(const params::Params& p) {
  dem::RelaxSettings r;
  r.criteria.temperature_threshold = p.real("relax.T_th");
  r.max_steps = static_cast<std::uint64_t>(p.integer("relax.max_steps"));
  if (fire_method(p)) {
    read_fire(p, r);
    read_rest(p, r);
  }
  return r;
}

dem::RelaxSettings window_relax_settings(const params::Params& p) {
  dem::RelaxSettings r;
  if (fire_method(p)) read_fire(p, r);
  return r;
}

}  // namespace fj::pipeline
