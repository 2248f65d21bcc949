#pragma once
// The report's input (Report.h) as text tables, and back, exactly: a gallery commits them
// (data/report/<table>.tsv) beside its report.md, so that the report can be rendered again
// from the gallery alone, in seconds, by today's code (report --from-tables), and a test fails
// when the committed report is not what its tables give (issue 37: a gallery that cannot go
// stale unnoticed).
//
// One table per list of rows, tab-separated, a header line of column names first; numbers in
// %.17g (they read back to the same double, NaN and inf included), a list of numbers as one
// field joined by ','. A text field may hold neither a tab nor a newline (logic_error on write).
// Reading checks every table's header against today's columns and throws TableError naming the
// table, line and column of what does not fit, so a table of an older layout is never misread.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/Report.h"

namespace fj::report {

class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Table name (without .tsv) -> its text. Every table is present, with no rows when empty.
using ReportTables = std::map<std::string, std::string>;

ReportTables to_tables(const ReportInput& in);
// The names of the tables to_tables writes (without .tsv): what a tables folder must hold.
const std::vector<std::string>& table_names();
// Throws TableError for a missing table, a header that is not today's, a row of the wrong
// width, or a field that does not parse.
ReportInput from_tables(const ReportTables& tables);

}  // namespace fj::report
