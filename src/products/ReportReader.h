#pragma once
// The report's input read from its manifest (stages/report.cpp): every input artifact verified
// and each group routed by the product that declares it (ProductSpec::report_sections, found
// through Registry's report_feed), into the header and data the report is rendered from
// (report/Report.h). No group is named here: a product's file says which section it feeds.

#include <filesystem>
#include <set>
#include <string>

#include "pipeline/files/Manifest.h"
#include "report/Report.h"

namespace fj::products {

struct ReportRead {
  report::ReportInput input;
  std::set<std::string> unused_groups;  // verified, but no section reads them
};

// Throws pipeline::InputError (exit 2) for a manifest that holds a group or param the report
// does not declare, a group holding an artifact of another stage, or a missing or corrupt
// artifact; `manifest_file` names the manifest in the message.
ReportRead read_report_input(const std::filesystem::path& root, const pipeline::Manifest& m,
                             const std::string& manifest_file);

}  // namespace fj::products
