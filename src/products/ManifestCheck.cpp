#include "products/ManifestCheck.h"

#include "pipeline/cli/InputError.h"
#include "products/Registry.h"

namespace fj::products {

namespace {

std::string group_names(const ProductSpec& spec) {
  std::string s;
  for (const GroupSpec& g : spec.groups) s += (s.empty() ? "" : ", ") + g.name;
  if (spec.carries_figures) s += ", and <figure>.<group> of every figure";
  return s.empty() ? "none" : s;
}

}  // namespace

void check_manifest(const ProductSpec& spec, const pipeline::Manifest& m,
                    const std::string& manifest_name) {
  const std::string where = "manifest " + manifest_name + ": product " + spec.name;
  if (m.product != spec.name)
    throw pipeline::InputError(where + " was asked for, but the manifest is of product " +
                               m.product);
  for (const pipeline::ManifestInput& in : m.inputs) {
    const auto g = declared_group(spec, in.group);
    if (!g)
      throw pipeline::InputError(where + " declares no group '" + in.group + "' (its groups: " +
                                 group_names(spec) + "; src/products/)");
    if (g->stage != in.stage)
      throw pipeline::InputError(where + ": group '" + in.group + "' holds " + g->stage +
                                 " artifacts, not " + in.stage + " (" + in.key + ")");
  }
  for (const auto& [name, value] : m.params)
    if (!declares_param(spec, name))
      throw pipeline::InputError(where + " declares no param '" + name + "' (src/products/)");
}

const ProductSpec& figure_of(const pipeline::Manifest& m, const std::string& manifest_name) {
  const ProductSpec* spec = find_product(m.product);
  if (!spec || !spec->figure())
    throw pipeline::InputError(manifest_name + ": unknown product '" + m.product +
                               "' (render knows " + figure_names() + ")");
  check_manifest(*spec, m, manifest_name);
  return *spec;
}

figures::TableBuilder tables_for(const pipeline::Manifest& m, const std::string& manifest_name) {
  return figure_of(m, manifest_name).tables;
}

std::vector<figures::DataTable> figure_tables(const figures::FigureInputs& inputs) {
  return tables_for(inputs.manifest(), inputs.manifest_name())(inputs);
}

}  // namespace fj::products
