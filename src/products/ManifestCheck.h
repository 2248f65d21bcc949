#pragma once
// A manifest against its product's declaration (ProductSpec.h): render and report read only
// what the product declares, so a group or param it does not declare, or a group holding
// another stage than declared, is bad input (pipeline::InputError, exit 2) that names the
// manifest, the product and the group.

#include <string>

#include "pipeline/files/Manifest.h"
#include "products/ProductSpec.h"

namespace fj::products {

void check_manifest(const ProductSpec& spec, const pipeline::Manifest& manifest,
                    const std::string& manifest_name);

// The figure product a manifest names, checked (check_manifest); InputError for a product that
// is not a registered figure.
const ProductSpec& figure_of(const pipeline::Manifest& manifest, const std::string& manifest_name);

// The table builder of a figure manifest's product, the manifest checked (figure_of): what
// render is given (figures::TablesFor).
figures::TableBuilder tables_for(const pipeline::Manifest& manifest, const std::string& manifest_name);

// The data tables of a figure manifest's inputs: tables_for, then the builder.
std::vector<figures::DataTable> figure_tables(const figures::FigureInputs& inputs);

}  // namespace fj::products
