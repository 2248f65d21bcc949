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

report::Sources report_sources() {
  report::Sources s;
  each_feed(&ProductSpec::report_sections,
            [&](const ProductSpec&, const std::string& prefix, const SectionFeed& f) {
              std::string* label = nullptr;
              switch (f.section) {
                case ReportSection::linear_regime_shears: label = &s.linear_regime; break;
                case ReportSection::loop_shears: label = &s.loops; break;
                case ReportSection::jump_shears: label = &s.jump; break;
                case ReportSection::omega_shears: label = &s.omega; break;
                case ReportSection::jump_phic: label = &s.jump_phic; break;
                case ReportSection::mu_phic: label = &s.mu_phic; break;
                case ReportSection::protocol_phic: label = &s.protocol_phic; break;
                case ReportSection::scaling: label = &s.scaling; break;
                case ReportSection::g0: label = &s.g0; break;
                case ReportSection::omega_phic:
                case ReportSection::statics:
                case ReportSection::finite_size_phic:
                case ReportSection::finite_size_g0: return;  // no row names these groups
              }
              *label += (label->empty() ? "" : " and ") + prefix + f.group;
            });
  each_feed(&ProductSpec::report_params,
            [&](const ProductSpec&, const std::string& prefix, const ParamFeed& f) {
              if (f.feeds == ReportParam::jump_mu) s.jump_mu = prefix + f.param;
            });
  return s;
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
