#include "store/Table.h"

#include <algorithm>
#include <stdexcept>

namespace fj::store {

Table::Table(std::vector<std::string> names) {
  for (auto& n : names) add_column(n);
}

void Table::add_column(const std::string& name, std::vector<double> values) {
  if (name.empty() || name.find('/') != std::string::npos)
    throw std::invalid_argument("table: bad column name '" + name + "'");
  if (std::find(names_.begin(), names_.end(), name) != names_.end())
    throw std::invalid_argument("table: duplicate column " + name);
  if (!columns_.empty() && values.size() != rows())
    throw std::invalid_argument("table: column " + name + " has another length");
  names_.push_back(name);
  columns_.push_back(std::move(values));
}

void Table::add_row(const std::vector<double>& row) {
  if (row.size() != columns_.size()) throw std::invalid_argument("table: row of wrong width");
  for (std::size_t k = 0; k < row.size(); ++k) columns_[k].push_back(row[k]);
}

const std::vector<double>& Table::column(const std::string& name) const {
  auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) throw std::out_of_range("table: no column " + name);
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

void put_table(Content& c, const std::string& group, const Table& t, const Units& units) {
  require_units_of("table " + group, t.names(), units);
  c.set_attribute(group, "columns", t.names());
  c.set_attribute(group, "rows", static_cast<std::int64_t>(t.rows()));
  for (const auto& name : t.names()) {
    c.put(group + "/" + name, t.column(name));
    c.set_unit(group + "/" + name, units.at(name));
  }
}

Table get_table(const Content& c, const std::string& group) {
  const auto* names = c.attribute(group, "columns");
  if (names == nullptr || !std::holds_alternative<std::vector<std::string>>(*names))
    throw std::runtime_error("table " + group + ": no columns attribute");
  Table t;
  for (const auto& name : std::get<std::vector<std::string>>(*names))
    t.add_column(name, c.get<double>(group + "/" + name));
  return t;
}

}  // namespace fj::store
