#pragma once
// The artifacts a manifest names, read verified, by group. A group is asked for with the stage
// its artifacts must come from: an input of another stage (by the manifest's line or by the
// artifact's own provenance) is bad input, naming the manifest, the group and the key.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "pipeline/files/Manifest.h"
#include "store/Artifact.h"

namespace fj::figures {

class FigureInputs {
 public:
  // Reads every input of `manifest` from the store under `root` (pipeline::read_input): a
  // missing or unverifiable artifact is an InputError / ArtifactError (exit 2).
  FigureInputs(const std::filesystem::path& root, pipeline::Manifest manifest,
               std::string manifest_name);

  const pipeline::Manifest& manifest() const { return manifest_; }
  const std::string& manifest_name() const { return name_; }

  // The artifacts of `group` in manifest order, each checked to be of `stage`; an empty group
  // is allowed unless `required` (then InputError).
  std::vector<const store::Artifact*> group(const std::string& group, const std::string& stage,
                                            bool required = true) const;
  // A param of the manifest; InputError naming the manifest when absent.
  double param(const std::string& name) const;

 private:
  pipeline::Manifest manifest_;
  std::string name_;
  std::map<std::string, store::Artifact> by_key_;
};

}  // namespace fj::figures
