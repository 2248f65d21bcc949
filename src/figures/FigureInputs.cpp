#include "figures/FigureInputs.h"

#include "pipeline/paths/InputArtifact.h"
#include "pipeline/cli/InputError.h"

namespace fj::figures {

FigureInputs::FigureInputs(const std::filesystem::path& root, pipeline::Manifest manifest,
                           std::string manifest_name)
    : manifest_(std::move(manifest)), name_(std::move(manifest_name)) {
  for (const auto& key : manifest_.all_keys()) {
    try {
      by_key_.emplace(key, pipeline::read_input(root, key));
    } catch (const pipeline::InputError& e) {
      throw pipeline::InputError(name_ + ": " + e.what());
    }
  }
}

std::vector<const store::Artifact*> FigureInputs::group(const std::string& group,
                                                        const std::string& stage,
                                                        bool required) const {
  std::vector<const store::Artifact*> out;
  for (const auto& in : manifest_.inputs) {
    if (in.group != group) continue;
    const store::Artifact& a = by_key_.at(in.key);
    const std::string& actual = a.provenance.stage;
    if (in.stage != stage || actual != stage)
      throw pipeline::InputError(name_ + ": group '" + group + "' takes " + stage +
                                 " artifacts, but key " + in.key + " is listed as " + in.stage +
                                 (actual == in.stage ? std::string()
                                                     : " and the artifact is a " + actual +
                                                           " artifact"));
    out.push_back(&a);
  }
  if (out.empty() && required)
    throw pipeline::InputError(name_ + ": product " + manifest_.product + " needs the group '" +
                               group + "' (" + stage + " artifacts), which is empty or absent");
  return out;
}

double FigureInputs::param(const std::string& name) const {
  if (!manifest_.has_param(name))
    throw pipeline::InputError(name_ + ": product " + manifest_.product + " needs the param '" +
                               name + "'");
  return manifest_.param(name);
}

}  // namespace fj::figures
