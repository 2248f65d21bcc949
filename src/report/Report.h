#pragma once
// The whole report from what it reads: the header and the rows (Rows.h) in, one Markdown page
// out. stages/report.cpp fills the input from verified artifacts, or reads it back from a
// gallery's tables (ReportTables.h); both then go through report_text, so a committed report is
// always what its committed tables give under today's rules.

#include <string>

#include "report/Markdown.h"
#include "report/Rows.h"

namespace fj::report {

struct ReportInput {
  Header header;
  ReportData data;
};

// Every section of the report (Markdown.h) from its input.
std::string report_text(const ReportInput& in);

}  // namespace fj::report
