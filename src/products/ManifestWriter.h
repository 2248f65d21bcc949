#pragma once
// How plan fills a manifest: through its product's declaration, so that a manifest can never
// hold a group or param its product does not declare, and a group's stage is written from the
// declaration, not typed again. An undeclared name is plan's own bug: std::logic_error naming
// the product and the name, before anything is written.

#include <string>

#include "pipeline/files/Manifest.h"
#include "products/ProductSpec.h"

namespace fj::products {

// It holds the manifest by pointer: the manifest must outlive it (plan's products are a deque,
// whose elements stay put).
class ManifestWriter {
 public:
  ManifestWriter(const ProductSpec& spec, pipeline::Manifest& manifest);

  void add(const std::string& group, const std::string& key);
  void param(const std::string& name, double value);

  const ProductSpec& spec() const { return *spec_; }

 private:
  const ProductSpec* spec_;
  pipeline::Manifest* manifest_;
};

}  // namespace fj::products
