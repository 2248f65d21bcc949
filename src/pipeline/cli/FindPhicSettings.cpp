#include "pipeline/cli/FindPhicSettings.h"

#include "pipeline/cli/ShearSettings.h"
#include "pipeline/cli/StageKeys.h"

namespace fj::pipeline {

std::vector<std::string> find_phic_param_keys(const params::Params& p) {
  if (static_phi_c(p)) return {"find_phic.method", "find_phic.G_th"};
  std::vector<std::string> keys = shear_param_keys();
  keys.insert(keys.end(), {"find_phic.gamma0", "find_phic.G_th"});
  return keys;
}

JammingSearch jamming_search(const params::Params& p) {
  JammingSearch s;
  s.by_static = static_phi_c(p);
  s.gamma0 = s.by_static ? 0.0 : p.real("find_phic.gamma0");
  s.g_threshold = p.real("find_phic.G_th");
  return s;
}

}  // namespace fj::pipeline
