#pragma once
// Every product, in one explicit list (Registry.cpp): to add a figure, write its file
// src/products/<Name>.cpp (its ProductSpec and table builder), add one line to the list, and
// write figures/<name>.gp; then give plan (src/dag/Plan.cpp) the jobs its groups hold.

#include <optional>
#include <string>
#include <vector>

#include "products/ProductSpec.h"

namespace fj::products {

// Every product in the registry's order: the figures, then the report.
const std::vector<const ProductSpec*>& all_products();

// The product of that name, or null.
const ProductSpec* find_product(const std::string& name);
// The product of that name; std::logic_error when none is registered (a programming error:
// plan names only registered products).
const ProductSpec& product(const std::string& name);

// The declaration of a manifest group of `spec`, with its full name: its own groups (patterns
// matched), and for the report "<figure>.<group>" of every figure. nullopt when undeclared.
std::optional<GroupSpec> declared_group(const ProductSpec& spec, const std::string& group);
// Whether `spec` declares the param (for the report: "<figure>.<param>" too).
bool declares_param(const ProductSpec& spec, const std::string& name);

// "fig1 fig2 ...": the names of the figure products, for --help.
std::string figure_names();

}  // namespace fj::products
