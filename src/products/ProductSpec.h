#pragma once
// What a product is (a figure or the report): the groups of artifacts its manifest may hold,
// each with the one stage its artifacts come from, the params it carries, the jobs its groups
// hold (its plan), the report sections its groups feed, and for a figure the function that
// turns its inputs into data tables. One file per product declares one
// (src/products/<Product>.cpp); Registry.cpp lists them. plan asks each product for its jobs and
// writes manifests only through these declarations, render finds the tables through them, the
// report routes each group by them, and render and report refuse a manifest that holds anything
// they do not declare (ManifestCheck.h).

#include <string>
#include <vector>

#include "figures/TableBuilder.h"
#include "params/Params.h"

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

class JobPlanner;
class ManifestWriter;
// A product's plan: the jobs of its groups, asked of the planner, and its params, written into
// its manifest through the writer (only what the product declares).
using PlanJobs = void (*)(JobPlanner& jobs, ManifestWriter& manifest);

// The lists of the report's data (report::ReportData) a group's artifacts join; stages/report.cpp
// fills each. Every shear the report verifies also joins the static-vs-dynamic table.
enum class ReportSection {
  linear_regime_shears,  // G vs gamma0 at one phi, per mu (claims 1, 2)
  loop_shears,           // stress-strain loops, kept whole (claim 2's loop)
  jump_shears,           // G vs phi at one mu (claim 3)
  omega_shears,          // G, G'' vs omega (claim 6)
  jump_phic,             // the phi_c of the jump's states
  omega_phic,            // the phi_c of the omega sweep's states
  mu_phic,               // phi_c and Z0 per mu and sample (claim 5, the jamming point)
  protocol_phic,         // phi_c of other relaxation protocols (the protocol table)
  statics,               // the static response of every saved state (G_static)
  scaling,               // the scaling fit (claim 4)
  g0,                    // G0, a and Z0 per mu, and G0 vs Z0 - 3 (claims 5, 7)
  finite_size_phic,      // phi_c at another N (the finite-size table)
  finite_size_g0,        // G0 and a at another N
};
struct SectionFeed {
  std::string group;  // the product's group (a pattern as in GroupSpec)
  ReportSection section;
};
// The params of the report's data (report::ReportData) a product's params give.
enum class ReportParam { linear_regime_phi, jump_mu, omega_mu, omega_gamma0 };
struct ParamFeed {
  std::string param;
  ReportParam feeds;
};

struct ProductSpec {
  std::string name;  // the manifest's product line, figures/<name>.gp, the output's name
  ProductKind kind = ProductKind::figure;
  std::string description;
  std::vector<GroupSpec> groups = {};
  std::vector<std::string> params = {};  // param names its manifest may carry (a list: repeated)
  // The preset keys it owns (figures.<name>.* or <name>.*: which runs it needs, the paper's
  // values the defaults), joined to the stages' keys by pipeline_schema() (Registry.h).
  std::vector<params::Rule> keys = {};
  figures::TableBuilder tables = nullptr;  // figures only
  // Whether a preset makes the product (null: every preset), and the jobs of its groups.
  bool (*made)(const params::Params& p) = nullptr;
  PlanJobs plan = nullptr;
  // The groups and params whose values report sections read; any other group is verified only.
  std::vector<SectionFeed> report_sections = {};
  std::vector<ParamFeed> report_params = {};
  // The report carries every figure's groups and params as well, under "<figure>.<name>".
  bool carries_figures = false;

  bool figure() const { return kind == ProductKind::figure; }
};

}  // namespace fj::products
