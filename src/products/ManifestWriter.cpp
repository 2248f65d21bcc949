#include "products/ManifestWriter.h"

#include <stdexcept>

#include "products/Registry.h"

namespace fj::products {

ManifestWriter::ManifestWriter(const ProductSpec& spec, pipeline::Manifest& manifest)
    : spec_(&spec), manifest_(&manifest) {
  manifest_->product = spec.name;
}

void ManifestWriter::add(const std::string& group, const std::string& key) {
  const auto g = declared_group(*spec_, group);
  if (!g)
    throw std::logic_error("plan: product " + spec_->name + " declares no group '" + group +
                           "' (src/products/)");
  manifest_->add(group, g->stage, key);
}

void ManifestWriter::param(const std::string& name, double value) {
  if (!declares_param(*spec_, name))
    throw std::logic_error("plan: product " + spec_->name + " declares no param '" + name +
                           "' (src/products/)");
  manifest_->param(name, value);
}

}  // namespace fj::products
