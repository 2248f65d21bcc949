#include "products/Registry.h"

#include <stdexcept>

namespace fj::products {

// Each is defined in its product's file, <Product>.cpp.
const ProductSpec& fig1_product();
const ProductSpec& fig2_product();
const ProductSpec& fig3_product();
const ProductSpec& fig4_product();
const ProductSpec& fig5_product();
const ProductSpec& s1_product();
const ProductSpec& s2_product();
const ProductSpec& s3_product();
const ProductSpec& s4_product();
const ProductSpec& s5_product();
const ProductSpec& s6_product();
const ProductSpec& s7_product();
const ProductSpec& s8_product();
const ProductSpec& finite_size_product();
const ProductSpec& protocol_product();
const ProductSpec& report_product();

// The one list of products: an explicit list, built on first use (no static-initialisation
// order to depend on).
const std::vector<const ProductSpec*>& all_products() {
  static const std::vector<const ProductSpec*> list = {
      &fig1_product(), &fig2_product(), &fig3_product(), &fig4_product(), &fig5_product(),
      &s1_product(),   &s2_product(),   &s3_product(),   &s4_product(),   &s5_product(),
      &s6_product(),   &s7_product(),   &s8_product(),   &finite_size_product(),
      &protocol_product(), &report_product(),
  };
  return list;
}

const ProductSpec* find_product(const std::string& name) {
  for (const ProductSpec* p : all_products())
    if (p->name == name) return p;
  return nullptr;
}

const ProductSpec& product(const std::string& name) {
  if (const ProductSpec* p = find_product(name)) return *p;
  throw std::logic_error("no product '" + name + "' in the registry (src/products/Registry.cpp)");
}

std::optional<GroupSpec> declared_group(const ProductSpec& spec, const std::string& group) {
  for (const GroupSpec& g : spec.groups)
    if (matches(g.name, group)) return GroupSpec{group, g.stage, g.description};
  if (spec.carries_figures)
    for (const ProductSpec* f : all_products()) {
      const std::string prefix = f->name + ".";
      if (!f->figure() || group.compare(0, prefix.size(), prefix) != 0) continue;
      if (auto g = declared_group(*f, group.substr(prefix.size()))) {
        g->name = group;
        return g;
      }
    }
  return std::nullopt;
}

bool declares_param(const ProductSpec& spec, const std::string& name) {
  for (const std::string& p : spec.params)
    if (p == name) return true;
  if (spec.carries_figures)
    for (const ProductSpec* f : all_products()) {
      const std::string prefix = f->name + ".";
      if (f->figure() && name.compare(0, prefix.size(), prefix) == 0 &&
          declares_param(*f, name.substr(prefix.size())))
        return true;
    }
  return false;
}

std::string figure_names() {
  std::string names;
  for (const ProductSpec* p : all_products())
    if (p->figure()) names += (names.empty() ? "" : " ") + p->name;
  return names;
}

}  // namespace fj::products
