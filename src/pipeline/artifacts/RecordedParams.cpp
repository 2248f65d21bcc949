#include "pipeline/artifacts/RecordedParams.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>

#include "params/Number.h"
#include "pipeline/cli/InputError.h"
#include "store/CanonicalParams.h"

namespace fj::pipeline {

namespace {

// The node at the dotted key under `root`; an undefined node when a part is absent. reset(), not
// operator=, which would assign into the tree.
YAML::Node at(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);
  for (std::size_t begin = 0; begin <= key.size();) {
    const std::size_t dot = std::min(key.find('.', begin), key.size());
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = std::as_const(node)[key.substr(begin, dot - begin)];
    if (!child) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(child);
    begin = dot + 1;
  }
  return node;
}

// The scalar at the dotted key, nullopt when absent.
std::optional<std::string> scalar(const store::Artifact& a, const std::string& key) {
  const YAML::Node node = at(YAML::Load(a.provenance.parameters), key);
  if (!node) return std::nullopt;
  if (!node.IsScalar())
    throw InputError(a.file.string() + ": the recorded param " + key + " is not a scalar");
  return node.Scalar();
}

}  // namespace

std::optional<double> recorded_real(const store::Artifact& a, const std::string& key) {
  const std::optional<std::string> text = scalar(a, key);
  if (!text) return std::nullopt;
  const std::optional<double> v = params::parse_real(*text);
  if (!v)
    throw InputError(a.file.string() + ": the recorded param " + key + " = '" + *text +
                     "' is not a number");
  return v;
}

std::optional<std::string> recorded_text(const store::Artifact& a, const std::string& key) {
  return scalar(a, key);
}

double required_real(const store::Artifact& a, const std::string& key) {
  const std::optional<double> v = recorded_real(a, key);
  if (!v) throw InputError(a.file.string() + " does not record the param " + key);
  return *v;
}

std::string required_text(const store::Artifact& a, const std::string& key) {
  const std::optional<std::string> v = recorded_text(a, key);
  if (!v) throw InputError(a.file.string() + " does not record the param " + key);
  return *v;
}

std::string recorded_params_except(const store::Artifact& a, const std::vector<std::string>& keys) {
  YAML::Node params = YAML::Load(a.provenance.parameters);
  for (const std::string& key : keys) {
    const std::size_t dot = key.rfind('.');
    YAML::Node parent = dot == std::string::npos ? params : at(params, key.substr(0, dot));
    if (parent && parent.IsMap()) parent.remove(key.substr(dot == std::string::npos ? 0 : dot + 1));
  }
  return store::canonical_params(params);
}

}  // namespace fj::pipeline
