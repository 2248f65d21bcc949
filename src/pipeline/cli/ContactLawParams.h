#pragma once
// The contact law of SPEC §2 (dem/ContactLaw.h) and its params keys, in one place: which keys
// make it (model.kn, model.kt, model.eta_n, model.eta_t, model.tangential_rule; mu comes from
// its own key, compress.mu or the stage's --mu), how the tangential rule is spelled ("frozen",
// the paper's; "rescale", LAMMPS'), and the law from any lookup of those keys: a stage's params
// (StageCli.h) or the params an artifact recorded (CompressArtifact.h).

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "dem/ContactLaw.h"

namespace fj::pipeline {

// The law's real keys and the field each sets.
inline constexpr std::pair<const char*, double dem::ContactLaw::*> kContactLawReals[] = {
    {"model.kn", &dem::ContactLaw::kn},
    {"model.kt", &dem::ContactLaw::kt},
    {"model.eta_n", &dem::ContactLaw::eta_n},
    {"model.eta_t", &dem::ContactLaw::eta_t}};
inline constexpr const char* kTangentialRuleKey = "model.tangential_rule";

// Every key of the law but mu, for the keys of the stages that read it (StageKeys.h).
std::vector<std::string> contact_law_keys();

// "rescale" -> kRescale, anything else (the schema allows "frozen" only besides) -> kFrozen.
dem::TangentialRule tangential_rule_of(const std::string& text);
std::string tangential_rule_text(dem::TangentialRule rule);

// The law whose keys `real` and `text` look up, with friction `mu`.
dem::ContactLaw contact_law_from(const std::function<double(const std::string&)>& real,
                                 const std::function<std::string(const std::string&)>& text,
                                 double mu);

}  // namespace fj::pipeline
