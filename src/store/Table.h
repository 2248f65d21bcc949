#pragma once
// A table of named double columns of equal length: time series (time, strain, shear_stress,
// pressure, Z, sliding_fraction, ...) or any other table. Stored as one 1-D dataset per column
// under a group, whose attribute `columns` keeps the column order and `rows` the length; each
// column's dataset carries its `unit`.

#include <string>
#include <vector>

#include "store/Content.h"

namespace fj::store {

class Table {
 public:
  Table() = default;
  explicit Table(std::vector<std::string> names);

  void add_column(const std::string& name, std::vector<double> values = {});
  void add_row(const std::vector<double>& row);  // one value per column, in column order

  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& column(const std::string& name) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// `units` names the unit of every column, and only of columns (std::logic_error otherwise: a
// writer cannot add a column and forget its unit).
void put_table(Content& content, const std::string& group, const Table& table, const Units& units);
Table get_table(const Content& content, const std::string& group);

}  // namespace fj::store
