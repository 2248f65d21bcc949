#pragma once
// Every product, in one explicit list (Registry.cpp): to add a figure, write its file
// src/products/<Name>.cpp (its ProductSpec: groups, params, plan, table builder, the report
// sections it feeds), add one line to the list, and write figures/<name>.gp. plan asks the
// products for their jobs in the list's order, and the report routes groups through them.

#include <optional>
#include <string>
#include <vector>

#include "params/Schema.h"
#include "products/ProductSpec.h"
#include "report/Rows.h"

namespace fj::products {

// The schema every params file is checked against, by plan and every stage alike: the stages'
// keys (params::stage_rules) and each product's own (ProductSpec::keys, each under
// figures.<name>. or <name>.), with the rules between keys. std::logic_error on first use when a
// product declares a key outside its own prefixes (a programming error).
const params::Schema& pipeline_schema();
// The same of any list of products (pipeline_schema is that of all_products()); a key given twice,
// by two products or by a product and a stage, is refused too (std::logic_error).
params::Schema schema_of(const std::vector<const ProductSpec*>& products);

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

// A group of the report's manifest that a report section reads: the section, the product it is
// carried from and its group there (a figure's name and group; the report's own: "report",
// "trelax.phic").
struct ReportFeed {
  ReportSection section;
  std::string product, group;
};
std::optional<ReportFeed> report_feed(const std::string& group);
// The report's data a param of the report's manifest ("<figure>.<param>") gives; nullopt: none.
std::optional<ReportParam> report_param(const std::string& name);
// The manifest group each report section is read from ("<figure>.<group>"), and the param of
// ReportData::jump_mu, for the rows' "how computed" (report::Sources).
report::Sources report_sources();
// "<figure>.<group>, ...": the groups report sections read, for --help.
std::string report_groups_read();

// The names of the figure products, space-separated, for --help.
std::string figure_names();

}  // namespace fj::products
