#pragma once
// What a product is (a figure or the report): the groups of artifacts its manifest may hold,
// each with the one stage its artifacts come from, the params it carries, and for a figure the
// function that turns its inputs into data tables. One file per product declares one
// (src/products/<Product>.cpp); Registry.cpp lists them. plan writes manifests only through
// these declarations, render finds the tables through them, and render and report refuse a
// manifest that holds anything they do not declare (ManifestCheck.h).

#include <string>
#include <vector>

#include "figures/TableBuilder.h"

namespace fj::products {

// A group of a manifest. A name may hold the pattern "<n>", which stands for 1 to 12 decimal
// digits: the finite-size groups N<n>.phic and N<n>.g0, one per N of a preset.
struct GroupSpec {
  std::string name;
  std::string stage;        // the stage every artifact of the group comes from
  std::string description;  // what the group is, for --help and docs
};

// Whether a manifest group name is an instance of a declared name (equal, or "<n>" matched).
bool matches(const std::string& declared, const std::string& group);

enum class ProductKind { figure, report };

struct ProductSpec {
  std::string name;  // the manifest's product line, figures/<name>.gp, the output's name
  ProductKind kind = ProductKind::figure;
  std::string description;
  std::vector<GroupSpec> groups;
  std::vector<std::string> params;  // param names its manifest may carry (a list: repeated)
  figures::TableBuilder tables = nullptr;  // figures only
  // The report carries every figure's groups and params as well, under "<figure>.<name>".
  bool carries_figures = false;
  // The report: the groups its sections read (patterns as in GroupSpec); any other declared
  // group is verified and said to be unused.
  std::vector<std::string> read_by_sections;

  bool figure() const { return kind == ProductKind::figure; }
};

}  // namespace fj::products
