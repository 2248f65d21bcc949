#include "pipeline/cli/ContactLawParams.h"

namespace fj::pipeline {

std::vector<std::string> contact_law_keys() {
  std::vector<std::string> keys;
  for (const auto& [key, field] : kContactLawReals) keys.push_back(key);
  keys.push_back(kTangentialRuleKey);
  return keys;
}

dem::TangentialRule tangential_rule_of(const std::string& text) {
  return text == "rescale" ? dem::TangentialRule::kRescale : dem::TangentialRule::kFrozen;
}

std::string tangential_rule_text(dem::TangentialRule rule) {
  return rule == dem::TangentialRule::kRescale ? "rescale" : "frozen";
}

dem::ContactLaw contact_law_from(const std::function<double(const std::string&)>& real,
                                 const std::function<std::string(const std::string&)>& text,
                                 double mu) {
  dem::ContactLaw law;
  for (const auto& [key, field] : kContactLawReals) law.*field = real(key);
  law.mu = mu;
  law.rule = tangential_rule_of(text(kTangentialRuleKey));
  return law;
}

}  // namespace fj::pipeline
