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
      &s6_product(),   &s7_product(),   &s8_product(),   &protocol_product(),
      &finite_size_product(), &report_product(),
  };
  return list;
}

params::Schema schema_of(const std::vector<const ProductSpec*>& products) {
  std::vector<params::Rule> rules = params::stage_rules();
  for (const ProductSpec* p : products) {
    const std::string own = p->name + ".", figure = "figures." + own;
    for (const params::Rule& r : p->keys) {
      if (r.key.compare(0, own.size(), own) != 0 && r.key.compare(0, figure.size(), figure) != 0)
        throw std::logic_error("product " + p->name + " declares the key " + r.key +
                               ", outside its own " + figure + "* and " + own + "*");
      rules.push_back(r);
    }
  }
  return params::Schema(std::move(rules), params::pipeline_key_rules());
}

const params::Schema& pipeline_schema() {
  static const params::Schema schema = schema_of(all_products());
  return schema;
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

namespace {

// The report's feeds under their names in its manifest: a figure's "<figure>.<group>", the
// report's own under theirs.
template <class Feed, class Visit>
void each_feed(const std::vector<Feed> ProductSpec::*list, Visit visit) {
  for (const ProductSpec* p : all_products()) {
    if (!p->figure() && !p->carries_figures) continue;
    const std::string prefix = p->carries_figures ? "" : p->name + ".";
    for (const Feed& f : p->*list) visit(*p, prefix, f);
  }
}

}  // namespace

std::optional<ReportFeed> report_feed(const std::string& group) {
  std::optional<ReportFeed> found;
  each_feed(&ProductSpec::report_sections,
            [&](const ProductSpec& p, const std::string& prefix, const SectionFeed& f) {
              if (found || group.compare(0, prefix.size(), prefix) != 0) return;
              const std::string inner = group.substr(prefix.size());
              if (matches(f.group, inner)) found = ReportFeed{f.section, p.name, inner};
            });
  return found;
}

std::optional<ReportParam> report_param(const std::string& name) {
  std::optional<ReportParam> found;
  each_feed(&ProductSpec::report_params,
            [&](const ProductSpec&, const std::string& prefix, const ParamFeed& f) {
              if (!found && name == prefix + f.param) found = f.feeds;
            });
  return found;
}

std::string report_groups_read() {
  std::string names;
  each_feed(&ProductSpec::report_sections,
            [&](const ProductSpec&, const std::string& prefix, const SectionFeed& f) {
              names += (names.empty() ? "" : ", ") + prefix + f.group;
            });
  return names;
}

std::string figure_names() {
  std::string names;
  for (const ProductSpec* p : all_products())
    if (p->figure()) names += (names.empty() ? "" : " ") + p->name;
  return names;
}

}  // namespace fj::products
