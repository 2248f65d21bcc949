#pragma once
// A figure's data table as gnuplot reads it: plain whitespace-separated text, a `#` line naming
// the columns, then the rows. A table with series has one block per series, blocks separated by
// two blank lines (gnuplot's `index`), and the first line of each block is the series title in
// double quotes (`title columnheader(1)`). Every block has at least one row (NaNs when the
// series is empty) so that block numbers stay those of the series.

#include <string>
#include <variant>
#include <vector>

namespace fj::figures {

using Cell = std::variant<double, std::string>;  // a number, or a plain word (an artifact key)
using Row = std::vector<Cell>;

struct Series {
  std::string title;
  std::vector<Row> rows;
};

class DataTable {
 public:
  DataTable(std::string name, std::vector<std::string> columns, bool with_series);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return columns_; }
  bool with_series() const { return with_series_; }
  const std::vector<Series>& series() const { return series_; }

  // A table without series has one implicit block; add_row appends to it.
  void add_row(Row row);
  // Starts a new block; add_row then appends to it.
  void add_series(std::string title);

  std::string text() const;

 private:
  std::string name_;
  std::vector<std::string> columns_;
  bool with_series_;
  std::vector<Series> series_;
};

// A double as gnuplot reads it back exactly (%.17g), NaN and infinities as NaN.
std::string format_number(double v);

}  // namespace fj::figures
