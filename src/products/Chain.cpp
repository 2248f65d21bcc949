#include "products/Chain.h"

#include "analysis/Format.h"
#include "params/Params.h"
#include "pipeline/cli/StageKeys.h"

namespace fj::products {

using analysis::fmt_g;
using params::real_text;

std::vector<std::string> Chain::sets() const {
  std::vector<std::string> out;
  if (disks) out.push_back("generate.N=" + std::to_string(*disks));
  if (rule) out.push_back(rule->rest ? "relax.rule=rest" : "relax.rule=cold");
  if (rule && rule->rest) {
    out.push_back("relax.force_tol=" + real_text(rule->force_tol));
    out.push_back("relax.P_floor=" + real_text(rule->p_floor));
  }
  if (rule && rule->own_generate())
    out.push_back(rule->fire ? "relax.method=fire" : "relax.method=dynamics");
  if (t_relax) out.push_back("relax.t_relax_min=" + real_text(*t_relax));
  return out;
}

std::string Chain::label() const {
  const std::string rule_text =
      rule ? " " + pipeline::rule_label(rule->rest, rule->force_tol, rule->p_floor, rule->fire) : "";
  return (disks ? " N=" + std::to_string(*disks) : std::string()) + rule_text +
         (t_relax ? " t_relax_min=" + fmt_g(*t_relax) : std::string());
}

std::vector<std::string> ShearProtocol::sets() const {
  std::vector<std::string> out;
  if (omega) out.push_back("shear.omega=" + real_text(*omega));
  if (cycles) out.push_back("shear.cycles=" + std::to_string(*cycles));
  return out;
}

std::string ShearProtocol::label() const {
  return (omega ? " omega=" + fmt_g(*omega) : "") + (cycles ? " cycles=" + std::to_string(*cycles) : "");
}

}  // namespace fj::products
